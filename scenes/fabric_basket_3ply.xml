<!-- 2x2 basket weave of 3-ply yarns (preset three-ply: touching plies, ply helix
     -25 deg, fibre twist -30 deg) on the draped cloth, wool-like grey-green.
     fabricgen render scenes/fabric_basket_3ply.xml -o docs/fabric_basket_3ply.png -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="384"/>
    <integrator type="path">
        <integer name="max_depth" value="8"/>
        <!-- a key light and a sky: sampling both at every vertex beats choosing one -->
        <string name="emitter_sampling" value="all"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="1.6, 2.2, 3.0" target="0, -0.05, 0" up="0, 1, 0"/></transform>
        <sampler type="multijitter"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="288"/>
        </film>
    </sensor>
    <bsdf type="fabric" id="cloth">
        <string name="draft" value="basket 2"/>
        <string name="preset" value="three-ply"/>
        <integer name="repeat_u" value="30"/>
        <integer name="repeat_v" value="30"/>
        <rgb name="warp_albedo" value="0.45, 0.55, 0.42"/>
        <rgb name="weft_albedo" value="0.70, 0.72, 0.62"/>
        <float name="alpha" value="0.35"/>
        <float name="thickness" value="3"/>
        <float name="flyaway_density" value="0.25"/>
        <float name="sliding" value="0.1"/>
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
