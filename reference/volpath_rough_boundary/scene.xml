<!-- volpath_rough_boundary (issue 16, item 5): a rough dielectric sphere (ggx alpha 0.2,
     ior 1.33) holding an isotropic medium (sigma_t 1.5, albedo 0.9/0.9/0.6; emitter sampling
     on), beside a rough dielectric cube (beckmann alpha 0.1, ior 1.5) holding an absorbing,
     back-scattering medium (sigma_t 3, albedo 0.3, hg g = -0.4), on a floor under an area
     light and a constant environment. volpath max_depth 16. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="volpath"><integer name="max_depth" value="16"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="38"/>
        <transform name="to_world"><lookat origin="0, 1.2, 5" target="0, 0.1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/><integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="90"/><translate x="-0.5" y="3" z="0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/><translate y="-0.9"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.6" y="-0.1" z="0"/><float name="radius" value="0.8"/>
        <bsdf type="roughdielectric">
            <string name="distribution" value="ggx"/><float name="alpha" value="0.2"/>
            <float name="int_ior" value="1.33"/>
        </bsdf>
        <medium type="homogeneous" name="interior">
            <float name="sigma_t" value="1.5"/>
            <rgb name="albedo" value="0.9, 0.9, 0.6"/>
        </medium>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.45"/><rotate y="1" angle="25"/><translate x="0.9" y="-0.45" z="0.3"/></transform>
        <bsdf type="roughdielectric">
            <string name="distribution" value="beckmann"/><float name="alpha" value="0.1"/>
            <float name="int_ior" value="1.5"/>
        </bsdf>
        <medium type="homogeneous" name="interior">
            <float name="sigma_t" value="3"/>
            <float name="albedo" value="0.3"/>
            <phase type="hg"><float name="g" value="-0.4"/></phase>
        </medium>
    </shape>
</scene>
