<!-- bitmap_area_light: a rectangle area light whose radiance is the quadrants.png
     bitmap (sRGB-decoded, bilinear) and an obj quad light with the same bitmap
     through its vt; Mitsuba samples such lights through the texture (by texel
     luminance), we sample them uniformly by area: same expectation, the error
     ratio shows the cost. Diffuse ground and sphere, path max_depth=3. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="55"/>
        <transform name="to_world"><lookat origin="0, 2.5, 4.5" target="0, 0.6, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <texture type="bitmap" id="quadrants"><string name="filename" value="../assets/quadrants.png"/></texture>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.2" y="0.8"/><rotate x="1" angle="20"/><translate x="-1.2" y="1" z="-1.5"/></transform>
        <emitter type="area"><ref id="quadrants" name="radiance"/></emitter>
    </shape>
    <shape type="obj">
        <string name="filename" value="../assets/quad_uv.obj"/>
        <transform name="to_world"><scale x="1" y="0.8"/><translate x="1.2" y="1" z="-1.5"/></transform>
        <emitter type="area"><ref id="quadrants" name="radiance"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="0.5" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf>
    </shape>
</scene>
