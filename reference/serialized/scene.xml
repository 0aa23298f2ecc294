<!-- serialized: Mitsuba's serialized meshes, three in one file (meshes.serialized,
     written by make_serialized.py): shape_index 0, a single-precision UV sphere with
     vertex normals; shape_index 1, a double-precision torus without normals (smooth
     normals computed); shape_index 2, a quad with texture coordinates (checkerboard:
     uv as stored, no flip), face_normals on a second instance of the sphere.
     Rectangle area light and a dim constant environment, path max_depth 3.  test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 2, 6" target="0, 0.6, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="72"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.8"/><rotate x="1" angle="90"/><translate y="3.2" z="1"/></transform>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter>
    </shape>
    <shape type="serialized">
        <string name="filename" value="meshes.serialized"/>
        <transform name="to_world"><scale value="2.5"/><translate y="-0.4" z="-1.2"/></transform>
        <integer name="shape_index" value="2"/>
        <bsdf type="diffuse"><texture type="checkerboard" name="reflectance">
            <rgb name="color0" value="0.8, 0.7, 0.6"/><rgb name="color1" value="0.2, 0.3, 0.5"/>
            <transform name="to_uv"><scale x="4" y="2"/></transform>
        </texture></bsdf>
    </shape>
    <shape type="serialized">
        <string name="filename" value="meshes.serialized"/>
        <transform name="to_world"><scale value="0.6"/><translate x="-1.5" y="0.6"/></transform>
        <bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.7, 0.2, 0.1"/></bsdf>
    </shape>
    <shape type="serialized">
        <string name="filename" value="meshes.serialized"/>
        <integer name="shape_index" value="1"/>
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="60"/><translate y="0.7" z="0.3"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.6, 0.3"/></bsdf>
    </shape>
    <shape type="serialized">
        <string name="filename" value="meshes.serialized"/>
        <integer name="shape_index" value="0"/>
        <boolean name="face_normals" value="true"/>
        <transform name="to_world"><scale value="0.5"/><translate x="1.6" y="0.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
    </shape>
</scene>
