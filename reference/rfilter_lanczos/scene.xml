<!-- rfilter_lanczos: reconstruction filter only: rfilter lanczos (Mitsuba's defaults).  64x64 film,
     path max_depth=1 (emitters only): thin emissive strips at several angles,
     sub-pixel emissive dots and a sharp-edged square on black.
     Each emitter sits at its own depth (z = 0.002 k), so overlaps are not coplanar.  test spp 64 -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <integrator type="path"><integer name="max_depth" value="1"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 0, 3.3" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/><integer name="height" value="64"/>
            <rfilter type="lanczos"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <shape type="rectangle"><transform name="to_world"><scale x="1.6" y="0.012"/><rotate z="1" angle="7"/><translate x="-0.60" y="0.50" z="0.002"/></transform><emitter type="area"><rgb name="radiance" value="4, 1, 1"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale x="1.6" y="0.012"/><rotate z="1" angle="24"/><translate x="-0.30" y="0.25" z="0.004"/></transform><emitter type="area"><rgb name="radiance" value="1, 4, 1"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale x="1.6" y="0.012"/><rotate z="1" angle="41"/><translate x="0.00" y="0.00" z="0.006"/></transform><emitter type="area"><rgb name="radiance" value="1, 1, 4"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale x="1.6" y="0.012"/><rotate z="1" angle="58"/><translate x="0.30" y="-0.25" z="0.008"/></transform><emitter type="area"><rgb name="radiance" value="3, 3, 1"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale x="1.6" y="0.012"/><rotate z="1" angle="75"/><translate x="0.60" y="-0.50" z="0.010"/></transform><emitter type="area"><rgb name="radiance" value="1, 3, 3"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="-1.000" y="-0.850" z="0.012"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="-1.000" y="-0.980" z="0.014"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="-1.000" y="-1.110" z="0.016"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="-0.590" y="-0.850" z="0.018"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="-0.590" y="-0.980" z="0.020"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="-0.590" y="-1.110" z="0.022"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="-0.180" y="-0.850" z="0.024"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="-0.180" y="-0.980" z="0.026"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="-0.180" y="-1.110" z="0.028"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="0.230" y="-0.850" z="0.030"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="0.230" y="-0.980" z="0.032"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="0.230" y="-1.110" z="0.034"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="0.640" y="-0.850" z="0.036"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="0.640" y="-0.980" z="0.038"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="0.640" y="-1.110" z="0.040"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="1.050" y="-0.850" z="0.042"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="1.050" y="-0.980" z="0.044"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.011"/><translate x="1.050" y="-1.110" z="0.046"/></transform><emitter type="area"><rgb name="radiance" value="8, 8, 8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.2"/><rotate z="1" angle="10"/><translate x="0.85" y="0.8" z="0.048"/></transform><emitter type="area"><rgb name="radiance" value="2, 2, 2"/></emitter></shape>
</scene>
