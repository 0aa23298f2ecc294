<!-- metals: eight spheres (radius 0.5, pole toward the camera, so alpha_u runs around
     the view axis) over a textured diffuse floor, lit by a constant environment
     (radiance 0.3) and a rectangular area light above-left.  path max_depth=4.
     top row:    conductor Au | conductor Cu | conductor Al | roughconductor ggx alpha 0.15 Au
     bottom row: roughconductor beckmann 0.3 Cu sample_visible=false |
                 roughconductor ggx alpha_u 0.05 alpha_v 0.35 Al |
                 roughconductor beckmann alpha_u 0.4 alpha_v 0.08, eta/k given, specular_reflectance |
                 roughconductor ggx, alpha from a bitmap (ramp.png, luminance), material none. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="4"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="42"/>
        <transform name="to_world"><lookat origin="0, 0.6, 6.5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.5" y="1"/><rotate x="1" angle="60"/><translate x="-2" y="4" z="3"/></transform>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/><translate y="-1.15"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="../assets/quadrants.png"/>
                <transform name="to_uv"><scale value="3"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere"><point name="center" x="-2.1" y="0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="conductor"><string name="material" value="Au"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="-0.7" y="0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="conductor"><string name="material" value="Cu"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0.7" y="0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="conductor"><string name="material" value="Al"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="2.1" y="0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="material" value="Au"/><string name="distribution" value="ggx"/><float name="alpha" value="0.15"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="-2.1" y="-0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="material" value="Cu"/><float name="alpha" value="0.3"/><boolean name="sample_visible" value="false"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="-0.7" y="-0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="material" value="Al"/><string name="distribution" value="ggx"/>
            <float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.35"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0.7" y="-0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="distribution" value="beckmann"/>
            <float name="alpha_u" value="0.4"/><float name="alpha_v" value="0.08"/>
            <rgb name="eta" value="0.2, 0.9, 1.1"/><rgb name="k" value="3.9, 2.4, 2.1"/>
            <rgb name="specular_reflectance" value="0.9, 0.8, 1.0"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="2.1" y="-0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/>
            <texture type="bitmap" name="alpha"><string name="filename" value="../assets/ramp.png"/><boolean name="raw" value="true"/></texture></bsdf></shape>
</scene>
