<!-- spectra: spectra in an RGB renderer, converted as Mitsuba 3.9.1's RGB variants do
     (renderer/src/math/spectrum.rs): wavelength:value lists on diffuse reflectances
     (integrated with D65, clamped to [0, 1]; one goes out of gamut) and on an area
     light's radiance (the values of Mitsuba's own cbox light, no D65), a reflectance
     from a .spd file, a single-valued spectrum as a light's radiance (an equal-energy
     spectrum, not white in sRGB: 1.2048, 0.9483, 0.9089 per unit) and as a reflectance
     (grey), a point light with a spectrum intensity, and a d65 environment with a
     scale.  path max_depth 3.  test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 1.6, 5" target="0, 0.7, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="96"/><integer name="height" value="72"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><spectrum type="d65" name="radiance"><float name="scale" value="0.2"/></spectrum></emitter>
    <emitter type="point">
        <point name="position" x="1.5" y="2.5" z="2"/>
        <spectrum name="intensity" value="400:2, 500:4, 600:6, 700:3"/>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="90"/><translate x="-0.8" y="2.8"/></transform>
        <emitter type="area"><spectrum name="radiance" value="400:0, 500:8, 600:15.6, 700:18.4"/></emitter>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.6" y="2.2" z="-0.8"/><float name="radius" value="0.2"/>
        <emitter type="area"><spectrum name="radiance" value="3"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><spectrum name="reflectance" filename="white.spd"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><translate z="-1.5"/></transform>
        <bsdf type="diffuse"><spectrum name="reflectance" value="0.6"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="-1.0" y="0.55" z="0.2"/><float name="radius" value="0.55"/>
        <bsdf type="diffuse"><spectrum name="reflectance" value="400:0.2, 500:0.5, 600:0.8, 700:0.3"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.3" y="0.5" z="0.5"/><float name="radius" value="0.5"/>
        <bsdf type="diffuse"><spectrum name="reflectance" value="400:0.9, 550:1.5, 700:-0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.3" y="0.45" z="-0.2"/><float name="radius" value="0.45"/>
        <bsdf type="roughplastic"><spectrum name="diffuse_reflectance" value="380:0.1, 480:0.6, 580:0.2, 780:0.05"/><float name="alpha" value="0.2"/></bsdf>
    </shape>
</scene>
