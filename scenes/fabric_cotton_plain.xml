<!-- Plain-weave cotton on the draped cloth (scenes/meshes/cloth_draped.obj, made by
     examples/drape.rs). Single-ply staple yarns (preset cotton: W 0.9, psi -30 deg),
     warp and weft in two tones of one dyed cotton, light flyaways, and the yarn diffuse lobe (diffuse_reflectance and _transmittance:
     the share of the energy the flakes absorb that the yarn returns diffusely, coloured by
     the yarn's albedo) for the matte look of staple cotton.
     fabricgen render scenes/fabric_cotton_plain.xml -o docs/fabric_cotton_plain.png -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="384"/>
    <integrator type="path"><integer name="max_depth" value="8"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="1.6, 2.2, 3.0" target="0, -0.05, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="288"/>
        </film>
    </sensor>
    <bsdf type="fabric" id="cloth">
        <string name="draft" value="plain"/>
        <string name="preset" value="cotton"/>
        <integer name="repeat_u" value="60"/>
        <integer name="repeat_v" value="60"/>
        <rgb name="warp_albedo" value="0.80, 0.22, 0.12"/>
        <rgb name="weft_albedo" value="0.88, 0.45, 0.20"/>
        <float name="alpha" value="0.35"/>
        <float name="thickness" value="3"/>
        <float name="flyaway_density" value="0.15"/>
        <float name="sliding" value="0.2"/>
        <rgb name="diffuse_reflectance" value="0.30, 0.12, 0.06"/>
        <rgb name="diffuse_transmittance" value="0.10, 0.04, 0.02"/>
    </bsdf>
    <shape type="obj">
        <string name="filename" value="meshes/cloth_draped.obj"/>
        <ref id="cloth"/>
    </shape>
    <!-- floor -->
    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/><translate y="-0.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.35, 0.33, 0.3"/></bsdf>
    </shape>
    <!-- key light, fill from the sky -->
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.8"/><lookat origin="-2.5, 4, 2" target="0, 0, 0" up="0, 1, 0"/></transform>
        <emitter type="area"><rgb name="radiance" value="9"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.25, 0.28, 0.32"/></emitter>
</scene>
