<!-- spot_directional: a spot light from above (cutoff 30, beam_width 15: linear
     falloff ring), a second spot (default beam_width 3/4 cutoff) projecting the
     quadrants.png texture at the back wall, and a directional light given by
     direction with an rgb irradiance; diffuse ground, wall, cube and sphere;
     black background. path max_depth=3. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="55"/>
        <transform name="to_world"><lookat origin="0, 2.5, 5" target="0, 0.5, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="spot">
        <transform name="to_world"><lookat origin="-0.5, 4, 1" target="-0.3, 0, 0.3" up="0, 0, 1"/></transform>
        <rgb name="intensity" value="30, 28, 24"/>
        <float name="cutoff_angle" value="30"/>
        <float name="beam_width" value="15"/>
    </emitter>
    <emitter type="spot">
        <transform name="to_world"><lookat origin="0, 1.5, 3" target="0, 1.2, -1.5" up="0, 1, 0"/></transform>
        <rgb name="intensity" value="25"/>
        <float name="cutoff_angle" value="20"/>
        <texture type="bitmap" name="texture">
            <string name="filename" value="../assets/quadrants.png"/>
        </texture>
    </emitter>
    <emitter type="directional">
        <vector name="direction" value="0.6, -1, -0.4"/>
        <rgb name="irradiance" value="0.4, 0.5, 0.7"/>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><translate y="3" z="-1.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.4"/><rotate y="1" angle="30"/><translate x="0.9" y="0.4" z="0"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.6, 0.9"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.4" y="0.5" z="0.4"/><float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.4, 0.2"/></bsdf>
    </shape>
</scene>
