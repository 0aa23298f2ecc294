<!-- face_normals: the same low-poly UV sphere (8x4, obj) three times, lit by a
     point light, path max_depth=2 (direct only):
     left   = obj with vn (smooth interpolated vertex normals),
     middle = same file with face_normals=true (flat facets, vn ignored),
     right  = obj without vn (normals computed by the loader, angle-weighted). test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1.5, 8" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="point">
        <point name="position" x="-3" y="4" z="6"/>
        <rgb name="intensity" value="150"/>
    </emitter>
    <bsdf type="diffuse" id="mat"><rgb name="reflectance" value="0.8, 0.8, 0.8"/></bsdf>
    <shape type="obj">
        <string name="filename" value="../assets/lowpoly_vn.obj"/>
        <transform name="to_world"><rotate y="1" angle="10"/><translate x="-2.3"/></transform>
        <ref id="mat"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="../assets/lowpoly_vn.obj"/>
        <boolean name="face_normals" value="true"/>
        <transform name="to_world"><rotate y="1" angle="10"/></transform>
        <ref id="mat"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="../assets/lowpoly_novn.obj"/>
        <transform name="to_world"><rotate y="1" angle="10"/><translate x="2.3"/></transform>
        <ref id="mat"/>
    </shape>
</scene>
