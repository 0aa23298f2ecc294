<!-- sampler_stratified: Mitsuba's stratified sampler on a direct-lit scene (direct integrator,
     one elliptical disk area light giving soft shadows; a disk because Mitsuba and we both sample it by the same concentric map, so only the sampler differs, box filter, diffuse floor,
     cube and sphere). sample_count 12 is rounded up to 16 = 4x4 by both renderers. test spp 12 -->
<scene version="3.0.0">
    <default name="spp" value="12"/>
    <integrator type="direct"/>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 3, 4.5" target="0, 0.3, 0" up="0, 1, 0"/></transform>
        <sampler type="stratified"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="128"/>
            <string name="component_format" value="float32"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <!-- light: a 1.6 x 0.6 elliptical disk facing down (rotate x +90 maps +z to -y) -->
    <shape type="disk">
        <transform name="to_world"><scale x="0.8" y="0.3"/><rotate x="1" angle="90"/><translate x="0.4" y="2.2" z="0.3"/></transform>
        <emitter type="area"><rgb name="radiance" value="10, 9, 7.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale x="0.35" y="0.5" z="0.35"/><rotate y="1" angle="25"/><translate x="-0.9" y="0.5" z="-0.2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.8" y="0.5" z="0.3"/>
        <float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.3, 0.8"/></bsdf>
    </shape>
</scene>
