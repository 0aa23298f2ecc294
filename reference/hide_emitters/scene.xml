<!-- hide_emitters: path with hide_emitters=true.  A constant environment and a
     rectangular area light facing the camera both light the scene but are not
     visible to camera rays (background and the light's front appear black).
     max_depth=3. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path">
        <integer name="max_depth" value="3"/>
        <boolean name="hide_emitters" value="true"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 2, 5" target="0, 0.5, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="128"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.3, 0.35, 0.4"/></emitter>
    <!-- area light standing behind the objects, facing the camera (+z) -->
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.8" y="0.4"/><translate x="0" y="1.4" z="-1"/></transform>
        <emitter type="area"><rgb name="radiance" value="6, 5, 4"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="0.5" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.4, 0.2"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.4"/><rotate y="1" angle="20"/><translate x="0.8" y="0.4" z="-0.2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.9"/></bsdf>
    </shape>
</scene>
