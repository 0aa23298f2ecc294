<!-- texture: diffuse with a bitmap reflectance (assets/quadrants.png, 16x16 sRGB,
     bilinear, repeat).  Quadrants of the file: top-left red, top-right green,
     bottom-left blue, bottom-right yellow, each with a 2-px checker.
     top-left:     rectangle facing the camera (image appears upside down: uv(0,0) is
                   the file's top-left, rectangle uv=(x+1)/2,(y+1)/2)
     top-right:    obj quad with standard vt (flipped on load: appears upright)
     bottom-left:  cube rotated to show three faces (per-face uv)
     bottom-right: sphere with its pole rotated to +y
     Lit by a uniform constant environment (radiance 1), path max_depth=2. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 0, 6.5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="128"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <bsdf type="diffuse" id="tex">
        <texture type="bitmap" name="reflectance">
            <string name="filename" value="../assets/quadrants.png"/>
        </texture>
    </bsdf>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.9"/><translate x="-1.05" y="1.05"/></transform>
        <ref id="tex"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="../assets/quad_uv.obj"/>
        <transform name="to_world"><scale value="0.9"/><translate x="1.05" y="1.05"/></transform>
        <ref id="tex"/>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.55"/><rotate y="1" angle="35"/><rotate x="1" angle="25"/><translate x="-1.05" y="-1.05"/></transform>
        <ref id="tex"/>
    </shape>
    <shape type="sphere">
        <transform name="to_world"><rotate x="1" angle="-90"/><rotate y="1" angle="30"/><scale value="0.85"/><translate x="1.05" y="-1.05"/></transform>
        <ref id="tex"/>
    </shape>
</scene>
