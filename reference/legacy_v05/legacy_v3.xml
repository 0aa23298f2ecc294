<!-- Included by legacy_v05/scene.xml: a Mitsuba 3 file inside a 0.5 one, read as is. -->
<scene version="3.0.0">
    <bsdf type="plastic" id="plastic3">
        <rgb name="diffuse_reflectance" value="0.7, 0.15, 0.1"/>
        <float name="int_ior" value="1.5"/>
    </bsdf>
</scene>
