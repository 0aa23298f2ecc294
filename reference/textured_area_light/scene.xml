<!-- textured_area_light: area lights with spatially varying radiance, which
     Mitsuba samples through the texture (uniform in uv for a checkerboard):
     a rectangle with a checkerboard radiance (to_uv scale 3), an obj quad with
     texcoords and a checkerboard radiance (to_uv scale 2, uv from vt) and a disk
     with a checkerboard radiance over its (r, phi) parameterisation; they light a
     diffuse ground and sphere. Mitsuba's checkerboard colours are reflectances (at most 1), so the radiances are too. path max_depth=3, black background. test spp 32 -->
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
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.2" y="0.8"/><rotate x="1" angle="20"/><translate x="-1.2" y="1" z="-1.5"/></transform>
        <emitter type="area">
            <texture type="checkerboard" name="radiance">
                <rgb name="color0" value="1, 0.2, 0.2"/>
                <rgb name="color1" value="0.1, 0.35, 1"/>
                <transform name="to_uv"><scale x="3" y="3"/></transform>
            </texture>
        </emitter>
    </shape>
    <shape type="obj">
        <string name="filename" value="../assets/quad_uv.obj"/>
        <transform name="to_world"><scale x="1" y="0.8"/><translate x="1.2" y="1" z="-1.5"/></transform>
        <emitter type="area">
            <texture type="checkerboard" name="radiance">
                <rgb name="color0" value="0.2, 1, 0.2"/>
                <rgb name="color1" value="0.7, 0.5, 0.1"/>
                <transform name="to_uv"><scale x="2" y="2"/></transform>
            </texture>
        </emitter>
    </shape>
    <shape type="disk">
        <transform name="to_world"><scale value="0.8"/><rotate x="1" angle="90"/><translate y="1.8" z="0.3"/></transform>
        <emitter type="area">
            <texture type="checkerboard" name="radiance">
                <rgb name="color0" value="1"/>
                <rgb name="color1" value="0.15"/>
                <transform name="to_uv"><scale x="2" y="4"/></transform>
            </texture>
        </emitter>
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
