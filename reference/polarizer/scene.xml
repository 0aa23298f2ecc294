<!-- polarizer: Mitsuba's polarizer, retarder and circular in an RGB variant (pass-throughs of
     weight 0.5·T, T and 0.5·T): three rectangles in front of diffuse spheres and the backdrop,
     lit by an area light and a constant environment; path max_depth 8. left: polarizer (theta 45,
     transmittance 0.8) | middle: retarder (delta 90, transmittance 0.6, 0.8, 1) | right: circular.
     test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="8"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1, 5.5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.8"/><rotate x="1" angle="90"/><translate y="3" z="1"/></transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/><translate y="-0.6"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.5, 0.4"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="5" y="3"/><translate y="1" z="-1.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.5, 0.7"/></bsdf>
    </shape>
    <shape type="sphere"><point name="center" x="-1.3" y="0" z="-0.3"/><float name="radius" value="0.55"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.2, 0.2"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0" y="0" z="-0.3"/><float name="radius" value="0.55"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.8, 0.2"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="1.3" y="0" z="-0.3"/><float name="radius" value="0.55"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.2"/></bsdf></shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.55" y="0.7"/><rotate y="1" angle="15"/><translate x="-1.3" y="0.1" z="0.7"/></transform>
        <bsdf type="polarizer"><float name="theta" value="45"/><rgb name="transmittance" value="0.8"/></bsdf></shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.55" y="0.7"/><translate x="0" y="0.1" z="0.7"/></transform>
        <bsdf type="retarder"><float name="delta" value="90"/><rgb name="transmittance" value="0.6, 0.8, 1"/></bsdf></shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.55" y="0.7"/><rotate y="1" angle="-15"/><translate x="1.3" y="0.1" z="0.7"/></transform>
        <bsdf type="circular"/></shape>
</scene>
