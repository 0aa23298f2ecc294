<!-- The scene of the compare tests (tests/compare_cli.rs, tests/compare_mitsuba.rs):
     a floor made of two diffuse halves (left: reflectance $left, right: 0.5), a
     green sphere, a small area light at x = $light_x overhead and a dim sky;
     path max_depth 2 (direct light with MIS). The tests alter one side only:
     -D left=0.51 (a 2 % brighter left half) or -D light_x=0.08 (the light moved
     by 8 % of its width). -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="left" value="0.5"/>
    <default name="light_x" value="0"/>
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 2.2, 4" target="0, 0.2, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <!-- a second camera, from the left (compare with sensor 1) -->
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world"><lookat origin="-3.5, 2, 2" target="0, 0.3, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="48"/><integer name="height" value="40"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1" y="2"/><rotate x="1" angle="-90"/><translate x="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="$left"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1" y="2"/><rotate x="1" angle="-90"/><translate x="1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.45" y="0.45" z="-0.3"/>
        <float name="radius" value="0.45"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.25, 0.6, 0.3"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="90"/><translate x="$light_x" y="2.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="12"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.15"/></emitter>
</scene>
