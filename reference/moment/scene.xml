<!-- moment: the moment integrator over path (max_depth 5) and direct; Mitsuba writes the first
     nested integrator's image as its RGB layer (then XYZ and second-moment AOVs). Same objects as
     direct_projective. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="moment">
        <integrator type="path" name="a"><integer name="max_depth" value="5"/></integrator>
        <integrator type="direct" name="b"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1.5, 5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/><integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.2, 0.25, 0.3"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="90"/><translate y="2.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="12"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/><translate y="-0.6"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.6, 0.5"/></bsdf>
    </shape>
    <shape type="sphere"><point name="center" x="-1.1" y="0" z="0"/><float name="radius" value="0.55"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.2, 0.2"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0.1" y="0" z="0"/><float name="radius" value="0.55"/>
        <bsdf type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.2"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="1.3" y="0" z="0"/><float name="radius" value="0.55"/>
        <bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.1, 0.3, 0.8"/><float name="alpha" value="0.15"/></bsdf></shape>
</scene>
