<!-- volpath_spectral (issue 16, item 5): coloured extinction. Left: a null sphere of a medium
     with sigma_t (1, 0.35, 0.08) x scale 3, albedo 0.9, hg g = 0.3 (spectral free-flight
     sampling). Right: a null sphere with grey sigma_t 2, coloured albedo (0.9, 0.6, 0.3),
     has_spectral_extinction false, isotropic. Floor, area light, constant environment.
     volpath max_depth 32. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="volpath"><integer name="max_depth" value="32"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="38"/>
        <transform name="to_world"><lookat origin="0, 1.2, 5" target="0, 0.1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/><integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.4"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="90"/><translate x="-0.5" y="3" z="0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/><translate y="-0.9"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.75" y="-0.1" z="0"/><float name="radius" value="0.7"/>
        <bsdf type="null"/>
        <medium type="homogeneous" name="interior">
            <rgb name="sigma_t" value="1, 0.35, 0.08"/>
            <float name="scale" value="3"/>
            <float name="albedo" value="0.9"/>
            <phase type="hg"><float name="g" value="0.3"/></phase>
        </medium>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.8" y="-0.2" z="0.2"/><float name="radius" value="0.6"/>
        <bsdf type="null"/>
        <medium type="homogeneous" name="interior">
            <float name="sigma_t" value="2"/>
            <rgb name="albedo" value="0.9, 0.6, 0.3"/>
            <boolean name="has_spectral_extinction" value="false"/>
        </medium>
    </shape>
</scene>
