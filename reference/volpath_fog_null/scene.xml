<!-- volpath_fog_null (issue 16, item 5): a cube of isotropic fog (sigma_t 1.2, albedo 0.85)
     behind a null boundary, a red diffuse sphere inside the fog, a floor and a small area
     light in the room outside the cube: next-event estimation through the null boundary
     and the medium (from medium events and from the sphere's surface inside the fog).
     The fog is a top-level medium referenced by the cube. volpath, unbounded depth.
     test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="volpath"/>
    <sensor type="perspective">
        <float name="fov" value="38"/>
        <transform name="to_world"><lookat origin="0, 1.2, 5" target="0, 0.1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/><integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <medium type="homogeneous" id="fog">
        <float name="sigma_t" value="1.2"/>
        <float name="albedo" value="0.85"/>
        <phase type="isotropic"/>
    </medium>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="90"/><translate x="-0.5" y="3" z="0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/><translate y="-0.9"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.8"/><rotate y="1" angle="30"/><translate y="-0.1"/></transform>
        <bsdf type="null"/>
        <ref name="interior" id="fog"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.1" y="-0.3" z="0.1"/><float name="radius" value="0.35"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.15, 0.1"/></bsdf>
    </shape>
</scene>
