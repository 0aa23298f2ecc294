<!-- shapes: the built-in shapes rectangle, cube, disk, sphere (center/radius and
     to_world) with to_world including rotate and non-uniform scale.
     Path max_depth=3, one rectangular area light above. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 2.5, 5" target="0, 0.4, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="128"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <!-- light: rectangle facing down (rotate x +90 maps +z to -y) -->
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.8" y="0.6"/><rotate x="1" angle="90"/><translate x="0.5" y="3" z="0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="12, 11, 9"/></emitter>
    </shape>
    <!-- floor: rectangle facing up -->
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
    </shape>
    <!-- cube: non-uniform scale, rotate about y, translate -->
    <shape type="cube">
        <transform name="to_world"><scale x="0.3" y="0.6" z="0.4"/><rotate y="1" angle="30"/><translate x="-1.3" y="0.6" z="0"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
    </shape>
    <!-- disk: non-uniform (elliptical) scale, tilted back 30 deg, standing up -->
    <shape type="disk">
        <transform name="to_world"><scale x="0.6" y="0.35"/><rotate x="1" angle="-30"/><translate x="0" y="0.7" z="-0.8"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.7, 0.3"/></bsdf>
    </shape>
    <!-- sphere by center/radius -->
    <shape type="sphere">
        <point name="center" x="1.2" y="0.45" z="0.2"/>
        <float name="radius" value="0.45"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.3, 0.8"/></bsdf>
    </shape>
    <!-- sphere by to_world (uniform scale + translate) -->
    <shape type="sphere">
        <transform name="to_world"><scale value="0.25"/><translate x="0.1" y="0.25" z="1.0"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.8, 0.2"/></bsdf>
    </shape>
    <!-- a tilted thin slab: cube with strongly non-uniform scale and rotation about z -->
    <shape type="cube">
        <transform name="to_world"><scale x="0.5" y="0.05" z="0.3"/><rotate z="1" angle="25"/><translate x="-0.5" y="0.35" z="1.2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.7, 0.7"/></bsdf>
    </shape>
</scene>
