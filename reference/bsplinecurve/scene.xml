<!-- bsplinecurve: uniform cubic B-spline round curves read from curves.txt
     (x y z radius per line, blank lines between curves): three tapered
     helical strands, a minimal four-point curve with a bulging radius, a
     straight tube from collinear evenly spaced points, an arch whose radius
     goes to 0 at both ends; no end caps (the open tube ends show the
     inside, culled); to_world scales and moves the positions only (radii
     stay as written); a checkerboard shows the uv convention (u around the
     curve, v over all segments). Path max_depth=3. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0.2, 2.2, 4.6" target="0, 0.55, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.8" y="0.5"/><rotate x="1" angle="90"/><translate x="-0.5" y="3" z="1"/></transform>
        <emitter type="area"><rgb name="radiance" value="11, 10, 9"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <!-- as written -->
    <shape type="bsplinecurve">
        <string name="filename" value="curves.txt"/>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.8, 0.2, 0.1"/>
                <rgb name="color1" value="0.9, 0.8, 0.4"/>
                <transform name="to_uv"><scale x="2" y="12"/></transform>
            </texture>
        </bsdf>
    </shape>
    <!-- scaled by 0.6 and moved: positions shrink, radii do not -->
    <shape type="bsplinecurve">
        <string name="filename" value="curves.txt"/>
        <transform name="to_world"><scale value="0.6"/><rotate y="1" angle="40"/><translate x="1.2" y="0" z="-0.6"/></transform>
        <bsdf type="roughconductor"><string name="material" value="Cu"/><float name="alpha" value="0.25"/></bsdf>
    </shape>
</scene>
