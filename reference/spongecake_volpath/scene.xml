<!-- spongecake_volpath: one SpongeCake layer of isotropic flakes (surface-like
     SGGX with alpha = 1, S = I: sigma(w) = 1, isotropic phase), optical thickness
     T = 1, albedo (0.9, 0.7, 0.4), multiple scattering by the exact random walk,
     on a 1.6 x 1.6 rectangle turned 35 deg about y. Lit from the front (area light
     up-left) and from behind (an area light seen through the slab, half covered).
     No other surfaces, so every light path is slab-only. The Mitsuba side,
     mitsuba_scene.xml, is a thin homogeneous medium (sigma_t 100, thickness 0.01)
     with the sggx phase of S = I inside a null-BSDF cube. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="-1"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="35"/>
        <transform name="to_world"><lookat origin="0, 0, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.8" y="0.8"/><rotate y="1" angle="35"/></transform>
        <bsdf type="spongecake">
            <string name="multiple" value="walk"/>
            <integer name="walks" value="1"/>
            <string name="layer1_flakes" value="surface"/>
            <vector name="layer1_normal" x="0" y="0" z="1"/>
            <float name="layer1_alpha" value="1"/>
            <float name="layer1_thickness" value="1"/>
            <rgb name="layer1_albedo" value="0.9, 0.7, 0.4"/>
        </bsdf>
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
