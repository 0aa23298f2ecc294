<!-- orthographic: to_world = scale 1.6 (half-width 1.6 units) then lookat from
     above at an angle; 96x64 film (half-height 1.6*64/96); near_clip 1,
     far_clip 20; area light and diffuse objects. path max_depth=3. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="orthographic">
        <float name="near_clip" value="1"/>
        <float name="far_clip" value="20"/>
        <transform name="to_world">
            <scale x="1.6" y="1.6"/>
            <lookat origin="2, 3, 4" target="0, 0.3, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <shape type="sphere">
        <point name="center" x="-1" y="2.5" z="1"/><float name="radius" value="0.3"/>
        <emitter type="area"><rgb name="radiance" value="20, 18, 15"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.1"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="../assets/quadrants.png"/>
                <string name="filter_type" value="nearest"/>
                <transform name="to_uv"><scale x="2" y="2"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.4"/><rotate y="1" angle="25"/><translate x="0.6" y="0.4" z="-0.3"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.9"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.5" y="0.5" z="0.5"/><float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.5, 0.2"/></bsdf>
    </shape>
</scene>
