<!-- path_depth3: Cornell box with boxes, path max_depth=3 (one indirect bounce), rr_depth=1 (Russian roulette from the first bounce). test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="3"/><integer name="rr_depth" value="1"/></integrator>

    <sensor type="perspective">
        <float name="fov" value="39.3077"/>
        <transform name="to_world"><lookat origin="0, 0, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="128"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.885809, 0.698859, 0.666422"/></bsdf>
    <bsdf type="diffuse" id="green"><rgb name="reflectance" value="0.105421, 0.37798, 0.076425"/></bsdf>
    <bsdf type="diffuse" id="red"><rgb name="reflectance" value="0.570068, 0.0430135, 0.0443706"/></bsdf>

    <shape type="obj">
        <string name="filename" value="../assets/cbox/cbox_luminaire.obj"/>
        <transform name="to_world"><translate y="-0.01"/></transform>
        <emitter type="area"><rgb name="radiance" value="18.387, 13.9873, 6.75357"/></emitter>
    </shape>
    <shape type="obj"><string name="filename" value="../assets/cbox/cbox_floor.obj"/><ref id="white"/></shape>
    <shape type="obj"><string name="filename" value="../assets/cbox/cbox_ceiling.obj"/><ref id="white"/></shape>
    <shape type="obj"><string name="filename" value="../assets/cbox/cbox_back.obj"/><ref id="white"/></shape>
    <shape type="obj"><string name="filename" value="../assets/cbox/cbox_greenwall.obj"/><ref id="green"/></shape>
    <shape type="obj"><string name="filename" value="../assets/cbox/cbox_redwall.obj"/><ref id="red"/></shape>
    <!-- the two boxes are in classic Cornell units (0..556); map them into the
         [-1,1]^3 box with a proper rotation (x and z mirrored) -->
    <shape type="obj">
        <string name="filename" value="../assets/cbox/cbox_largebox.obj"/>
        <transform name="to_world">
            <translate x="-278" z="-279.5"/><scale value="0.0035971223"/><rotate y="1" angle="180"/><translate y="-1"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="../assets/cbox/cbox_smallbox.obj"/>
        <transform name="to_world">
            <translate x="-278" z="-279.5"/><scale value="0.0035971223"/><rotate y="1" angle="180"/><translate y="-1"/>
        </transform>
        <ref id="white"/>
    </shape>
</scene>
