<!-- Silk-like 8/3 satin on the draped cloth: long warp floats of smooth filament
     yarn (psi 0, low alpha) give the satin sheen; the weft is a darker tone.
     fabricgen render scenes/fabric_satin.xml -o docs/fabric_satin.png -->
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
        <string name="draft" value="satin 8/3"/>
        <integer name="repeat_u" value="30"/>
        <integer name="repeat_v" value="30"/>
        <float name="width" value="0.95"/>
        <float name="psi" value="0"/>
        <float name="u_max" value="12"/>
        <rgb name="warp_albedo" value="0.92, 0.72, 0.30"/>
        <rgb name="weft_albedo" value="0.55, 0.35, 0.12"/>
        <float name="alpha" value="0.08"/>
        <float name="thickness" value="4"/>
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
