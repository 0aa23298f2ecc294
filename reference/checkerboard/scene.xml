<!-- checkerboard: checkerboard reflectance with to_uv (scale 4 then rotate 20 deg)
     on the ground; a checkerboard on a sphere whose color1 is a nested EXR bitmap
     (assets/tex_small.exr, linear float, wrap_mode clamp); a cube with an HDR
     (RGBE) bitmap reflectance (assets/tex_small.hdr, nearest, wrap_mode mirror,
     to_uv scale 1.5) and a rectangle with the default checkerboard colours (0.4 / 0.2).
     Constant environment, path max_depth=2. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 2.2, 4.5" target="0, 0.4, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="2.5"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.85, 0.8, 0.7"/>
                <rgb name="color1" value="0.1, 0.15, 0.3"/>
                <transform name="to_uv"><scale x="4" y="4"/><rotate z="1" angle="20"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.8" y="0.55" z="0"/><float name="radius" value="0.55"/>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.9"/>
                <texture type="bitmap" name="color1">
                    <string name="filename" value="../assets/tex_small.exr"/>
                    <string name="wrap_mode" value="clamp"/>
                </texture>
                <transform name="to_uv"><scale x="6" y="3"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.45"/><rotate y="1" angle="30"/><rotate x="1" angle="15"/><translate x="0.7" y="0.55" z="0.1"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="../assets/tex_small.hdr"/>
                <string name="filter_type" value="nearest"/>
                <string name="wrap_mode" value="mirror"/>
                <transform name="to_uv"><scale x="1.5" y="1.5"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.2" y="0.5"/><translate y="0.5" z="-1.5"/></transform>
        <bsdf type="diffuse"><texture type="checkerboard" name="reflectance"/></bsdf>
    </shape>
</scene>
