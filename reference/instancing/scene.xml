<!-- instancing: shapegroup + instance. Group "thing" (a smooth low-poly OBJ sphere in
     rough plastic, an analytic sphere, a disk and a checkerboard rectangle with its uv)
     is instanced three times: once before the group is declared (forward reference)
     with no to_world, once rotated, uniformly scaled and translated, once only
     translated; group "blocks" (a cube and the OBJ with face_normals) is instanced
     with a non-uniform scale and a rotation; group "unused" (a white sphere of radius 2
     that would hide the middle of the scene) is instanced by nothing and renders nothing.
     Rectangle area light, a dim constant environment, a floor, path max_depth 3.  test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world"><lookat origin="0, 3, 7" target="0, 0.5, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/><integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="1.2"/><rotate x="1" angle="90"/><translate y="4" z="1"/></transform>
        <emitter type="area"><rgb name="radiance" value="4"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>

    <shape type="instance">
        <ref id="thing"/>
    </shape>

    <shape type="shapegroup" id="thing">
        <shape type="obj">
            <string name="filename" value="../assets/lowpoly_vn.obj"/>
            <transform name="to_world"><scale value="0.5"/><translate y="0.5"/></transform>
            <bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.2, 0.4, 0.8"/></bsdf>
        </shape>
        <shape type="sphere">
            <point name="center" x="0.6" y="0.25" z="0.3"/><float name="radius" value="0.25"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.2, 0.1"/></bsdf>
        </shape>
        <shape type="disk">
            <transform name="to_world"><scale value="0.3"/><rotate y="1" angle="-30"/><translate x="-0.6" y="0.4" z="0.3"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.8, 0.2"/></bsdf>
        </shape>
        <shape type="rectangle">
            <transform name="to_world"><scale x="0.4" y="0.3"/><translate y="1.2" z="-0.6"/></transform>
            <bsdf type="diffuse"><texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.9"/><rgb name="color1" value="0.1, 0.5, 0.2"/>
                <transform name="to_uv"><scale x="4" y="3"/></transform>
            </texture></bsdf>
        </shape>
    </shape>

    <shape type="instance">
        <ref id="thing"/>
        <transform name="to_world"><rotate y="1" angle="60"/><scale value="0.7"/><translate x="-2" z="0.5"/></transform>
    </shape>
    <shape type="instance">
        <ref id="thing"/>
        <transform name="to_world"><translate x="2" z="-0.5"/></transform>
    </shape>

    <shape type="shapegroup" id="blocks">
        <shape type="cube">
            <transform name="to_world"><scale value="0.3"/><translate y="0.3"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.7, 0.3"/></bsdf>
        </shape>
        <shape type="obj">
            <string name="filename" value="../assets/lowpoly_vn.obj"/>
            <boolean name="face_normals" value="true"/>
            <transform name="to_world"><scale value="0.3"/><translate x="0.8" y="0.3"/></transform>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.5, 0.9"/></bsdf>
        </shape>
    </shape>
    <shape type="instance">
        <ref id="blocks"/>
        <transform name="to_world"><scale x="1.5" y="0.6" z="1"/><rotate y="1" angle="20"/><translate x="-0.6" z="2.2"/></transform>
    </shape>

    <shape type="shapegroup" id="unused">
        <shape type="sphere">
            <float name="radius" value="2"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="1"/></bsdf>
        </shape>
    </shape>
</scene>
