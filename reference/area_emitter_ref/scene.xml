<!-- area_emitter_ref: area emitters declared at the top level with an id and
     referenced from shapes (Mitsuba 3 attaches the emitter to the shape that
     references it; at the top level itself an area emitter is not a light):
     "lamp" is referenced by a rectangle before it is declared, "bulb" by a sphere
     as a named reference, and "unused" (very bright) by nothing, so it lights
     nothing.  A diffuse box corner lit by the two, path max_depth 3.  test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 1.5, 5" target="0, 1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="72"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="90"/><translate x="-0.8" y="2.6"/></transform>
        <ref id="lamp"/>
    </shape>
    <emitter type="area" id="lamp"><rgb name="radiance" value="6, 5, 4"/></emitter>
    <emitter type="area" id="bulb"><rgb name="radiance" value="2, 3, 6"/></emitter>
    <emitter type="area" id="unused"><rgb name="radiance" value="1000"/></emitter>
    <shape type="sphere">
        <point name="center" x="1" y="1.2" z="0"/><float name="radius" value="0.3"/>
        <ref name="light" id="bulb"/>
    </shape>
    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.7"/></bsdf>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><translate z="-1.5"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.4"/><rotate y="1" angle="30"/><translate x="-0.5" y="0.4" z="0.3"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.3, 0.2"/></bsdf>
    </shape>
</scene>
