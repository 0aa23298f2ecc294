<!-- Included by legacy_v05/scene.xml: a Mitsuba 0.6 file, upgraded on its own. -->
<scene version="0.6.0">
    <bsdf type="diffuse" id="floor">
        <texture type="checkerboard" name="diffuseReflectance">
            <rgb name="color0" value="0.75, 0.75, 0.7"/>
            <rgb name="color1" value="0.2, 0.25, 0.3"/>
            <float name="uscale" value="6"/><float name="vscale" value="3"/>
            <float name="uoffset" value="0.25"/><float name="voffset" value="0.1"/>
        </texture>
    </bsdf>
</scene>
