<!-- volpath_glass_hg (issue 16, item 5): a smooth glass sphere (dielectric, ior 1.5) filled
     with a forward-scattering homogeneous medium (sigma_t 2, albedo 0.95/0.8/0.5, hg g = 0.7,
     sample_emitters false, as Mitsuba advises behind a dielectric boundary), on a diffuse
     floor under a small area light and a dim constant environment. volpath max_depth 24.
     test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="volpath"><integer name="max_depth" value="24"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="38"/>
        <transform name="to_world"><lookat origin="0, 1.2, 5" target="0, 0.1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/><integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="90"/><translate x="-0.5" y="3" z="0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/><translate y="-0.9"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="0.05" z="0"/><float name="radius" value="0.95"/>
        <bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>
        <medium type="homogeneous" name="interior">
            <float name="sigma_t" value="2"/>
            <rgb name="albedo" value="0.95, 0.8, 0.5"/>
            <boolean name="sample_emitters" value="false"/>
            <phase type="hg"><float name="g" value="0.7"/></phase>
        </medium>
    </shape>
</scene>
