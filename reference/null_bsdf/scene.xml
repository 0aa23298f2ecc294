<!-- null_bsdf: the null BSDF, under a constant environment (radiance 0.3) and an area light
     above.  path max_depth=5.
     left:   a sphere with a null BSDF in front of a red diffuse sphere (invisible itself,
             but Mitsuba's path stops shadow rays there: the red sphere is lit only through BSDF
             sampling; ours passes them through, the same image with less noise)
     middle: blendbsdf (0.5) of null and diffuse white on a sphere (half transparent)
     right:  mask (0.6) over blendbsdf (0.3) of null and roughconductor ggx 0.1 on a sphere,
             in front of a green diffuse rectangle
     floor:  diffuse grey. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="5"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="42"/>
        <transform name="to_world"><lookat origin="0, 0.8, 6.5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.5" y="1"/><rotate x="1" angle="90"/><translate x="0" y="4" z="1"/></transform>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/><translate y="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.4"/></bsdf>
    </shape>
    <shape type="sphere"><point name="center" x="-2" y="0" z="0.6"/><float name="radius" value="0.8"/>
        <bsdf type="null"/>
    </shape>
    <shape type="sphere"><point name="center" x="-2" y="-0.3" z="-0.3"/><float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.15, 0.1"/></bsdf>
    </shape>
    <shape type="sphere"><point name="center" x="0" y="0" z="0"/><float name="radius" value="0.8"/>
        <bsdf type="blendbsdf">
            <float name="weight" value="0.5"/>
            <bsdf type="null"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.9"/></bsdf>
        </bsdf>
    </shape>
    <shape type="sphere"><point name="center" x="2" y="0" z="0"/><float name="radius" value="0.8"/>
        <bsdf type="mask">
            <float name="opacity" value="0.6"/>
            <bsdf type="blendbsdf">
                <float name="weight" value="0.3"/>
                <bsdf type="null"/>
                <bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.1"/></bsdf>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="1.2"/><translate x="2" y="0" z="-1.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.7, 0.3"/></bsdf>
    </shape>
</scene>
