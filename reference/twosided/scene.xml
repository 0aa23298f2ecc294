<!-- twosided: six rectangles under a uniform constant environment (radiance 1),
     path max_depth=2.  Top row shows the front sides (normals turned 50 deg toward
     the camera), bottom row the back sides (turned away).
     column 1: plain diffuse (one-sided: black from the back)
     column 2: twosided with one diffuse child (same on both sides)
     column 3: twosided with two children: front green, back blue. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="2"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 0, 7" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <bsdf type="diffuse" id="one"><rgb name="reflectance" value="0.8, 0.5, 0.2"/></bsdf>
    <bsdf type="twosided" id="two1">
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.2, 0.2"/></bsdf>
    </bsdf>
    <bsdf type="twosided" id="two2">
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.8, 0.2"/></bsdf>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.3, 0.9"/></bsdf>
    </bsdf>
    <shape type="rectangle"><transform name="to_world"><scale value="0.7"/><rotate y="1" angle="50"/><translate x="-1.8" y="0.85"/></transform><ref id="one"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.7"/><rotate y="1" angle="130"/><translate x="-1.8" y="-0.85"/></transform><ref id="one"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.7"/><rotate y="1" angle="-50"/><translate x="0" y="0.85"/></transform><ref id="two1"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.7"/><rotate y="1" angle="-130"/><translate x="0" y="-0.85"/></transform><ref id="two1"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.7"/><rotate y="1" angle="-50"/><translate x="1.8" y="0.85"/></transform><ref id="two2"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.7"/><rotate y="1" angle="-130"/><translate x="1.8" y="-0.85"/></transform><ref id="two2"/></shape>
</scene>
