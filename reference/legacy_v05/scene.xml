<!-- legacy_v05: a Mitsuba 0.5 scene file (version="0.5.0"), upgraded as Mitsuba 3
     does (upgrade_from_v1): camelCase names (maxDepth, sampleCount, toWorld,
     fovAxis, nearClip, componentFormat, intIOR, extIOR, flipNormals) become
     snake_case; diffuseReflectance of a diffuse BSDF becomes reflectance (here on a
     named texture child, in the included 0.6 file), while roughplastic keeps
     diffuse_reflectance; uscale/vscale/uoffset/voffset of a checkerboard become
     to_uv.  Includes carry their own version: legacy_v06.xml (0.6.0) is upgraded,
     legacy_v3.xml (3.0.0, snake_case already) is read as is.  Rectangle area light
     and a dim constant environment, path maxDepth 3.  test spp 32 -->
<scene version="0.5.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="maxDepth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <string name="fovAxis" value="y"/>
        <float name="nearClip" value="0.05"/>
        <transform name="toWorld"><lookat origin="0, 2.4, 5" target="0, 0.5, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sampleCount" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="72"/>
            <string name="componentFormat" value="float32"/>
        </film>
    </sensor>
    <include filename="legacy_v06.xml"/>
    <include filename="legacy_v3.xml"/>
    <emitter type="constant"><rgb name="radiance" value="0.15"/></emitter>
    <shape type="rectangle">
        <transform name="toWorld"><scale value="1.2"/><rotate x="1" angle="90"/><translate y="3.5"/></transform>
        <boolean name="flipNormals" value="false"/>
        <emitter type="area"><rgb name="radiance" value="4, 3.6, 3.2"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="toWorld"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <ref id="floor"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.1" y="0.6" z="0"/><float name="radius" value="0.6"/>
        <bsdf type="roughplastic">
            <float name="intIOR" value="1.6"/><float name="extIOR" value="1.0"/>
            <float name="alpha" value="0.2"/>
            <rgb name="diffuseReflectance" value="0.1, 0.3, 0.7"/>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.2" y="0.5" z="0.4"/><float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="diffuseReflectance" value="0.8, 0.6, 0.2"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.3" y="0.6" z="-0.2"/><float name="radius" value="0.6"/>
        <ref id="plastic3"/>
    </shape>
</scene>
