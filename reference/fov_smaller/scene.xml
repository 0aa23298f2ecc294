<!-- fov_smaller: camera model only. fov=50 with fov_axis="smaller" on a non-square
     64x96 film.  The scene is a 5x5 grid of emissive squares (red grows with +x,
     green with +y) at z=0, camera at z=4; path max_depth=1 (emitters only), box filter.
     test spp 16 -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <integrator type="path"><integer name="max_depth" value="1"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <string name="fov_axis" value="smaller"/>
        <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/><integer name="height" value="96"/>
            <rfilter type="box"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="-1.80" y="-1.80"/></transform><emitter type="area"><rgb name="radiance" value="0.20, 0.20, 1.00"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="-1.80" y="-0.90"/></transform><emitter type="area"><rgb name="radiance" value="0.20, 0.40, 0.93"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="-1.80" y="0.00"/></transform><emitter type="area"><rgb name="radiance" value="0.20, 0.60, 0.85"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="-1.80" y="0.90"/></transform><emitter type="area"><rgb name="radiance" value="0.20, 0.80, 0.78"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="-1.80" y="1.80"/></transform><emitter type="area"><rgb name="radiance" value="0.20, 1.00, 0.70"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="-0.90" y="-1.80"/></transform><emitter type="area"><rgb name="radiance" value="0.40, 0.20, 0.93"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="-0.90" y="-0.90"/></transform><emitter type="area"><rgb name="radiance" value="0.40, 0.40, 0.85"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="-0.90" y="0.00"/></transform><emitter type="area"><rgb name="radiance" value="0.40, 0.60, 0.78"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="-0.90" y="0.90"/></transform><emitter type="area"><rgb name="radiance" value="0.40, 0.80, 0.70"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="-0.90" y="1.80"/></transform><emitter type="area"><rgb name="radiance" value="0.40, 1.00, 0.62"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="0.00" y="-1.80"/></transform><emitter type="area"><rgb name="radiance" value="0.60, 0.20, 0.85"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="0.00" y="-0.90"/></transform><emitter type="area"><rgb name="radiance" value="0.60, 0.40, 0.78"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="0.00" y="0.00"/></transform><emitter type="area"><rgb name="radiance" value="0.60, 0.60, 0.70"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="0.00" y="0.90"/></transform><emitter type="area"><rgb name="radiance" value="0.60, 0.80, 0.62"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="0.00" y="1.80"/></transform><emitter type="area"><rgb name="radiance" value="0.60, 1.00, 0.55"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="0.90" y="-1.80"/></transform><emitter type="area"><rgb name="radiance" value="0.80, 0.20, 0.78"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="0.90" y="-0.90"/></transform><emitter type="area"><rgb name="radiance" value="0.80, 0.40, 0.70"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="0.90" y="0.00"/></transform><emitter type="area"><rgb name="radiance" value="0.80, 0.60, 0.62"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="0.90" y="0.90"/></transform><emitter type="area"><rgb name="radiance" value="0.80, 0.80, 0.55"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="0.90" y="1.80"/></transform><emitter type="area"><rgb name="radiance" value="0.80, 1.00, 0.47"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="1.80" y="-1.80"/></transform><emitter type="area"><rgb name="radiance" value="1.00, 0.20, 0.70"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="1.80" y="-0.90"/></transform><emitter type="area"><rgb name="radiance" value="1.00, 0.40, 0.62"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="1.80" y="0.00"/></transform><emitter type="area"><rgb name="radiance" value="1.00, 0.60, 0.55"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="1.80" y="0.90"/></transform><emitter type="area"><rgb name="radiance" value="1.00, 0.80, 0.47"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.3"/><translate x="1.80" y="1.80"/></transform><emitter type="area"><rgb name="radiance" value="1.00, 1.00, 0.40"/></emitter></shape>
</scene>
