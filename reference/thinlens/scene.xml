<!-- thinlens: aperture_radius 0.12, focus_distance 5 (the camera-space depth of
     the middle sphere; the near sphere and the textured back wall are blurred),
     fov 35 along y on a 96x72 film; constant environment plus an area light.
     path max_depth=3. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="thinlens">
        <float name="fov" value="35"/>
        <string name="fov_axis" value="y"/>
        <float name="aperture_radius" value="0.12"/>
        <float name="focus_distance" value="5"/>
        <transform name="to_world"><lookat origin="0, 0.8, 5" target="0, 0.6, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="72"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.8"/><rotate x="1" angle="90"/><translate y="3" z="1"/></transform>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="2"/><translate y="2" z="-3"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="../assets/quadrants.png"/>
                <transform name="to_uv"><scale x="3" y="2"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.9" y="0.5" z="2.5"/><float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.7, 0.3"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.3" y="0.6" z="0"/><float name="radius" value="0.6"/>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance"><string name="filename" value="../assets/quadrants.png"/></texture>
        </bsdf>
    </shape>
</scene>
