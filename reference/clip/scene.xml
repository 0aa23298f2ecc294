<!-- clip: perspective near_clip=3.2 and far_clip=6.5 (camera-space z planes).
     Camera at z=4 looking at -z.  Left: a sphere (centre z=0.5, radius 1) whose front cap
     is closer than near_clip, so the camera sees its inside (one-sided diffuse: black) through the cut.
     Middle: a rectangle at z=-1.5 (depth 5.5, visible).  Right: a rectangle at
     z=-3.0 (depth 7 > far_clip: not hit; the environment shows).  Uniform constant
     environment 1, path max_depth=2.  test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <float name="near_clip" value="3.2"/>
        <float name="far_clip" value="6.5"/>
        <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <shape type="sphere">
        <point name="center" x="-1.2" y="0" z="0.5"/><float name="radius" value="1"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.5, 0.3"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.0" y="1.5"/><translate x="1.0" z="-1.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.8"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.5" y="3"/><translate x="3.6" z="-3.0"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.2, 0.2"/></bsdf>
    </shape>
</scene>
