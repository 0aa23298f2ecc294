<!-- principled: seven spheres of Mitsuba's principled BSDF over a textured floor and in
     front of a textured backdrop, lit by a constant environment (radiance 0.3) and an
     area light above.  path max_depth=8.
     top row, left to right: defaults (base 0.5, roughness 0.5, specular 0.5) |
     metallic 1 coppery, roughness 0.25 | glass-like: spec_trans 1, eta 1.5, roughness 0.15,
     pale base colour | clearcoat 1, clearcoat_gloss 0.8 over a red base, roughness 0.7.
     bottom row: sheen 1 + sheen_tint 0.5 + flatness 0.5 on roughness 0.9 |
     anisotropic 0.8 half-metal with spec_tint 0.6 (roughness 0.4) |
     blendbsdf (weight 0.4) of a transmissive principled (spec_trans 0.6, specular 0.3) and
     a diffuse; the floor is a twosided principled with a bitmap base_color. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="8"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1.2, 7" target="0, 0.1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale x="2" y="1"/><rotate x="1" angle="90"/><translate x="0" y="4" z="0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/><translate y="-1.1"/></transform>
        <bsdf type="twosided">
            <bsdf type="principled">
                <texture type="bitmap" name="base_color">
                    <string name="filename" value="../assets/quadrants.png"/>
                    <transform name="to_uv"><scale value="4"/></transform>
                </texture>
                <float name="roughness" value="0.6"/>
                <float name="clearcoat" value="0.3"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="6" y="3"/><translate y="1.5" z="-2"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="../assets/quadrants.png"/>
                <transform name="to_uv"><scale value="4"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere"><point name="center" x="-2.4" y="0.9" z="0"/><float name="radius" value="0.55"/>
        <bsdf type="principled"/></shape>
    <shape type="sphere"><point name="center" x="-0.8" y="0.9" z="0"/><float name="radius" value="0.55"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.95, 0.64, 0.54"/>
            <float name="metallic" value="1"/><float name="roughness" value="0.25"/>
        </bsdf></shape>
    <shape type="sphere"><point name="center" x="0.8" y="0.9" z="0"/><float name="radius" value="0.55"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.9, 0.95, 1.0"/>
            <float name="spec_trans" value="1"/><float name="eta" value="1.5"/><float name="roughness" value="0.15"/>
        </bsdf></shape>
    <shape type="sphere"><point name="center" x="2.4" y="0.9" z="0"/><float name="radius" value="0.55"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.7, 0.1, 0.1"/>
            <float name="roughness" value="0.7"/>
            <float name="clearcoat" value="1"/><float name="clearcoat_gloss" value="0.8"/>
        </bsdf></shape>
    <shape type="sphere"><point name="center" x="-1.6" y="-0.5" z="0.6"/><float name="radius" value="0.55"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.2, 0.3, 0.8"/>
            <float name="roughness" value="0.9"/>
            <float name="sheen" value="1"/><float name="sheen_tint" value="0.5"/><float name="flatness" value="0.5"/>
        </bsdf></shape>
    <shape type="sphere"><point name="center" x="0" y="-0.5" z="0.6"/><float name="radius" value="0.55"/>
        <bsdf type="principled">
            <rgb name="base_color" value="0.3, 0.8, 0.4"/>
            <float name="metallic" value="0.5"/><float name="roughness" value="0.4"/>
            <float name="anisotropic" value="0.8"/><float name="spec_tint" value="0.6"/>
        </bsdf></shape>
    <shape type="sphere"><point name="center" x="1.6" y="-0.5" z="0.6"/><float name="radius" value="0.55"/>
        <bsdf type="blendbsdf">
            <float name="weight" value="0.4"/>
            <bsdf type="principled">
                <rgb name="base_color" value="0.9, 0.8, 0.3"/>
                <float name="spec_trans" value="0.6"/><float name="specular" value="0.3"/>
                <float name="roughness" value="0.3"/>
            </bsdf>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.6, 0.9"/></bsdf>
        </bsdf></shape>
</scene>
