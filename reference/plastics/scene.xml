<!-- plastics: eight spheres over a grey floor, constant environment (radiance 0.3) and an
     area light above-left.  path max_depth=4.
     top row:    plastic (defaults: polypropylene, rho 0.5) | plastic rho (0.8,0.2,0.1) |
                 plastic nonlinear, same rho | plastic, int_ior 1.9, textured diffuse_reflectance
     bottom row: roughplastic (defaults: beckmann 0.1) rho (0.1,0.3,0.8) |
                 roughplastic ggx 0.3, same rho | roughplastic ggx 0.3 nonlinear, same rho |
                 roughplastic beckmann 0.05, specular_reflectance 0.5, textured diffuse. test spp 32 -->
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
        <bsdf type="diffuse"><rgb name="reflectance" value="0.4"/></bsdf>
    </shape>
    <shape type="sphere"><point name="center" x="-2.1" y="0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="plastic"/></shape>
    <shape type="sphere"><point name="center" x="-0.7" y="0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.8, 0.2, 0.1"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0.7" y="0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.8, 0.2, 0.1"/><boolean name="nonlinear" value="true"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="2.1" y="0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="plastic"><float name="int_ior" value="1.9"/>
            <texture type="bitmap" name="diffuse_reflectance"><string name="filename" value="../assets/quadrants.png"/></texture></bsdf></shape>
    <shape type="sphere"><point name="center" x="-2.1" y="-0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.1, 0.3, 0.8"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="-0.7" y="-0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.3"/>
            <rgb name="diffuse_reflectance" value="0.1, 0.3, 0.8"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="0.7" y="-0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.3"/>
            <rgb name="diffuse_reflectance" value="0.1, 0.3, 0.8"/><boolean name="nonlinear" value="true"/></bsdf></shape>
    <shape type="sphere"><point name="center" x="2.1" y="-0.6" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><float name="alpha" value="0.05"/><rgb name="specular_reflectance" value="0.5"/>
            <texture type="bitmap" name="diffuse_reflectance"><string name="filename" value="../assets/quadrants.png"/></texture></bsdf></shape>
</scene>
