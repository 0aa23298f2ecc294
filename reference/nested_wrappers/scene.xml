<!-- nested_wrappers: wrappers nested deeper than one level, under a constant environment
     (radiance 0.25) and an area light at a grazing angle from the left.  path max_depth=4.
     top-left:     blendbsdf (weight ramp.png) of blendbsdf (0.5: diffuse red / roughconductor
                   ggx 0.15 Au) and roughplastic blue, on a sphere
     top-right:    blendbsdf (0.4) of normalmap (bumps_normal.png, raw) over diffuse and a
                   roughconductor (Cu, ggx 0.08), on a rectangle facing the camera. Not a smooth
                   conductor: Mitsuba 3.9.1's blendbsdf adds the other child's value to a delta
                   sample (see renderer/src/bsdf/blendbsdf.rs), so it cannot be the reference there
     bottom-left:  twosided of blendbsdf (0.5: diffuse yellow / normalmap over diffuse) with a
                   second (back) side bumpmap (bumps_height.png, scale 0.2) over diffuse green;
                   two rectangles, the left seen from the front, the right from the back
     bottom-right: mask (holes.png) of blendbsdf (0.5) of mask (0.5) over twosided diffuse white
                   and twosided roughconductor ggx 0.2, a rectangle in front of a blue
                   diffuse rectangle. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="4"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 0, 6.5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="128"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.25"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.5" y="2"/><rotate y="1" angle="75"/><translate x="-4" y="0.5" z="1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter>
    </shape>
    <shape type="sphere"><point name="center" x="-1.05" y="1.05" z="0"/><float name="radius" value="0.9"/>
        <bsdf type="blendbsdf">
            <texture type="bitmap" name="weight"><string name="filename" value="../assets/ramp.png"/><boolean name="raw" value="true"/></texture>
            <bsdf type="blendbsdf">
                <float name="weight" value="0.5"/>
                <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.15, 0.1"/></bsdf>
                <bsdf type="roughconductor"><string name="material" value="Au"/><string name="distribution" value="ggx"/><float name="alpha" value="0.15"/></bsdf>
            </bsdf>
            <bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.1, 0.2, 0.7"/><string name="distribution" value="ggx"/><float name="alpha" value="0.2"/></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.95"/><translate x="1.05" y="1.05"/></transform>
        <bsdf type="blendbsdf">
            <float name="weight" value="0.4"/>
            <bsdf type="normalmap">
                <texture type="bitmap" name="normalmap"><string name="filename" value="../assets/bumps_normal.png"/><boolean name="raw" value="true"/></texture>
                <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
            </bsdf>
            <bsdf type="roughconductor"><string name="material" value="Cu"/><string name="distribution" value="ggx"/><float name="alpha" value="0.08"/></bsdf>
        </bsdf>
    </shape>
    <bsdf type="twosided" id="sides">
        <bsdf type="blendbsdf">
            <float name="weight" value="0.5"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.8, 0.2"/></bsdf>
            <bsdf type="normalmap">
                <texture type="bitmap" name="normalmap"><string name="filename" value="../assets/bumps_normal.png"/><boolean name="raw" value="true"/></texture>
                <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
            </bsdf>
        </bsdf>
        <bsdf type="bumpmap">
            <texture type="bitmap"><string name="filename" value="../assets/bumps_height.png"/><boolean name="raw" value="true"/></texture>
            <float name="scale" value="0.2"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.7, 0.3"/></bsdf>
        </bsdf>
    </bsdf>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.45"/><rotate y="1" angle="20"/><translate x="-1.55" y="-1.05"/></transform>
        <ref id="sides"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.45"/><rotate y="1" angle="160"/><translate x="-0.55" y="-1.05"/></transform>
        <ref id="sides"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.9"/><rotate y="1" angle="-20"/><translate x="1.05" y="-1.05" z="0.4"/></transform>
        <bsdf type="mask">
            <texture type="bitmap" name="opacity"><string name="filename" value="../assets/holes.png"/><boolean name="raw" value="true"/></texture>
            <bsdf type="blendbsdf">
                <float name="weight" value="0.5"/>
                <bsdf type="mask">
                    <float name="opacity" value="0.5"/>
                    <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.9"/></bsdf></bsdf>
                </bsdf>
                <bsdf type="twosided"><bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.2"/></bsdf></bsdf>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.95"/><translate x="1.05" y="-1.05" z="-0.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.2, 0.8"/></bsdf>
    </shape>
</scene>
