<!-- bunny_ply: binary little-endian PLY (bunny.ply: positions + faces only, no
     normals: smooth normals are computed by the loader; 35947 vertices, 69451
     triangles) on a floor, rectangular area light, path max_depth=3. test spp 16 -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="35"/>
        <transform name="to_world"><lookat origin="0.3, 1.2, 3.5" target="0.05, 0.5, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="128"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="90"/><translate x="-0.8" y="2.5" z="1"/></transform>
        <emitter type="area"><rgb name="radiance" value="10, 10, 10"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.55"/></bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="bunny.ply"/>
        <transform name="to_world"><scale value="10"/><translate y="0.5457"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.7, 0.5"/></bsdf>
    </shape>
</scene>
