<!-- envmap: the lat-long envmap.exr (512x256, from mitsuba-scenes) with to_world
     rotation (y 60 deg, then x 10 deg) and scale 1.5, visible as the background;
     a diffuse ground, a diffuse sphere (NEE + MIS against the importance-sampled
     map) and a mirror sphere (BSDF-sampled hits of the map). path max_depth=3.
     test spp 16 -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="res" value="96"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world"><lookat origin="0, 1.6, 4.5" target="0, 0.4, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="envmap">
        <string name="filename" value="../assets/envmap.exr"/>
        <float name="scale" value="1.5"/>
        <transform name="to_world"><rotate y="1" angle="60"/><rotate x="1" angle="10"/></transform>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="2.5"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-0.7" y="0.6" z="0"/><float name="radius" value="0.6"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.5, 0.3"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.75" y="0.55" z="0.2"/><float name="radius" value="0.55"/>
        <bsdf type="conductor"/>
    </shape>
</scene>
