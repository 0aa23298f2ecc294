<!-- spongecake_volpath, Mitsuba side (rendered by render_references.py instead of
     scene.xml): the SpongeCake layer of scene.xml as a thin homogeneous medium,
     sigma_t 100 over a thickness of 0.01 (T = 1), albedo (0.9, 0.7, 0.4), sggx
     phase with S = I (a 1x1x1 six-channel grid volume, sggx_identity.vol), inside a
     null-BSDF cube; volpath with unlimited depth. Same camera and lights. -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="volpath"><integer name="max_depth" value="-1"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="35"/>
        <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <!-- the slab: [-0.8, 0.8]^2 x [-0.005, 0.005], sigma_t * thickness = 100 * 0.01 = T -->
    <shape type="cube">
        <transform name="to_world"><scale x="0.8" y="0.8" z="0.005"/><rotate y="1" angle="35"/></transform>
        <bsdf type="null"/>
        <medium name="interior" type="homogeneous">
            <float name="sigma_t" value="100"/>
            <rgb name="albedo" value="0.9, 0.7, 0.4"/>
            <phase type="sggx">
                <!-- S = identity (Sxx, Syy, Szz, Sxy, Sxz, Syz = 1, 1, 1, 0, 0, 0): isotropic flakes -->
                <volume type="gridvolume" name="S">
                    <string name="filename" value="sggx_identity.vol"/>
                </volume>
            </phase>
        </medium>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.5"/><lookat origin="-2, 2, 3" target="0, 0, 0" up="0, 1, 0"/></transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.4" y="0.7"/><translate x="0.55" y="-0.1" z="-1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="3"/></emitter>
    </shape>
</scene>
