<!-- glass: in front of a textured backdrop and over a textured floor, lit by a constant
     environment (radiance 0.4) and an area light above.  path max_depth=8.
     left to right: dielectric sphere (bk7/air defaults) | thindielectric slab (rectangle
     turned 30 deg, int_ior "acrylic glass") | roughdielectric ggx alpha 0.15 sphere
     (int_ior 1.5 as a number) | roughdielectric beckmann anisotropic 0.3/0.05 sphere with
     specular_transmittance, ext_ior "water" inside-out check of both eta sides |
     bottom centre: roughdielectric beckmann alpha 0.4 cube (0.05 above the floor: a
     face coplanar with the floor would make the two renderers break ties differently). test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="8"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="42"/>
        <transform name="to_world"><lookat origin="0, 0.8, 6.5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.4"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale x="2" y="1"/><rotate x="1" angle="90"/><translate x="0" y="4" z="0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter>
    </shape>
    <bsdf type="diffuse" id="tex">
        <texture type="bitmap" name="reflectance">
            <string name="filename" value="../assets/quadrants.png"/>
            <transform name="to_uv"><scale value="4"/></transform>
        </texture>
    </bsdf>
    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/><translate y="-1.1"/></transform>
        <ref id="tex"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="6" y="3"/><translate y="1.5" z="-2"/></transform>
        <ref id="tex"/>
    </shape>
    <shape type="sphere"><point name="center" x="-2.1" y="0.3" z="0"/><float name="radius" value="0.6"/>
        <bsdf type="dielectric"/></shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.5" y="0.7"/><rotate y="1" angle="30"/><translate x="-0.75" y="0.3" z="0.3"/></transform>
        <bsdf type="thindielectric"><string name="int_ior" value="acrylic glass"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0.6" y="0.3" z="0"/><float name="radius" value="0.6"/>
        <bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.15"/><float name="int_ior" value="1.5"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="2.1" y="0.3" z="0"/><float name="radius" value="0.6"/>
        <bsdf type="roughdielectric"><float name="alpha_u" value="0.3"/><float name="alpha_v" value="0.05"/>
            <string name="int_ior" value="water"/><float name="ext_ior" value="1.0"/>
            <rgb name="specular_transmittance" value="0.9, 0.7, 0.5"/></bsdf></shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.35"/><rotate y="1" angle="35"/><translate x="-0.4" y="-0.7" z="1.2"/></transform>
        <bsdf type="roughdielectric"><float name="alpha" value="0.4"/></bsdf></shape>
</scene>
