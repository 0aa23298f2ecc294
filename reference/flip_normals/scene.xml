<!-- flip_normals: area lights emit only on their front side, one-sided diffuse is
     black from behind, and flip_normals swaps the front side.
     Left light: rectangle facing the camera (+z), visible bright, lights the floor in front.
     Right light: same but flip_normals=true: the camera sees its black back and
     it lights the back wall behind it.  Middle: a diffuse rectangle facing the
     camera but with flip_normals=true (appears black), and a flipped diffuse
     sphere (black from outside).  Path max_depth=3. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world"><lookat origin="0, 1.6, 5" target="0, 0.8, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="128"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.5" y="0.4"/><translate x="-1.4" y="1.2" z="0"/></transform>
        <emitter type="area"><rgb name="radiance" value="8, 8, 6"/></emitter>
    </shape>
    <shape type="rectangle">
        <boolean name="flip_normals" value="true"/>
        <transform name="to_world"><scale x="0.5" y="0.4"/><translate x="1.4" y="1.2" z="0"/></transform>
        <emitter type="area"><rgb name="radiance" value="6, 8, 8"/></emitter>
    </shape>
    <shape type="rectangle">
        <boolean name="flip_normals" value="true"/>
        <transform name="to_world"><scale x="0.4" y="0.5"/><translate x="0" y="1.4" z="0.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf>
    </shape>
    <shape type="sphere">
        <boolean name="flip_normals" value="true"/>
        <point name="center" x="0" y="0.35" z="1.2"/><float name="radius" value="0.35"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf>
    </shape>
    <!-- floor and back wall -->
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="2"/><translate y="2" z="-1.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    </shape>
</scene>
