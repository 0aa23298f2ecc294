<!-- cylinder: Mitsuba's open tube (no caps) by p0/p1/radius and by to_world
     (rotate, uniform scale, translate); a checkerboard with to_uv shows the uv
     convention (u = phi/2pi from the frame's s axis, v from p0 to p1); a tilted
     twosided tube shows its inner wall; flip_normals with a one-sided diffuse
     (only the inside is lit from the front); a thin glowing tube as an area
     emitter beside a rectangle light. Path max_depth=3. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="42"/>
        <transform name="to_world"><lookat origin="0.3, 2.6, 5" target="0, 0.6, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="96"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.7" y="0.5"/><rotate x="1" angle="90"/><translate x="-0.6" y="3" z="0.8"/></transform>
        <emitter type="area"><rgb name="radiance" value="10, 9.5, 8"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.55"/></bsdf>
    </shape>
    <!-- upright checkered tube by p0/p1/radius -->
    <shape type="cylinder">
        <point name="p0" x="-1.3" y="0" z="0"/>
        <point name="p1" x="-1.3" y="1.4" z="-0.2"/>
        <float name="radius" value="0.4"/>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.8, 0.15, 0.1"/>
                <rgb name="color1" value="0.9, 0.85, 0.3"/>
                <transform name="to_uv"><scale x="1.5" y="2"/></transform>
            </texture>
        </bsdf>
    </shape>
    <!-- default unit tube along +z, placed by to_world, lying tilted: the inner wall is visible -->
    <shape type="cylinder">
        <float name="radius" value="0.7"/>
        <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="-60"/><rotate y="1" angle="25"/><translate x="0.2" y="0.35" z="0.3"/></transform>
        <bsdf type="twosided">
            <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.85, 0.6, 0.2"/></bsdf>
        </bsdf>
    </shape>
    <!-- flip_normals, one-sided: black outside, lit inside -->
    <shape type="cylinder">
        <point name="p0" x="1.3" y="0" z="-0.4"/>
        <point name="p1" x="1.3" y="0.9" z="-0.4"/>
        <float name="radius" value="0.35"/>
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.8, 0.3"/></bsdf>
    </shape>
    <!-- a glowing thin tube lying on the floor -->
    <shape type="cylinder">
        <point name="p0" x="-0.6" y="0.06" z="1.3"/>
        <point name="p1" x="1.4" y="0.06" z="1.0"/>
        <float name="radius" value="0.05"/>
        <emitter type="area"><rgb name="radiance" value="3, 6, 9"/></emitter>
    </shape>
</scene>
