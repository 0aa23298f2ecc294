<!-- volpath_camera_fog (issue 16, item 5): the camera inside a fog (sigma_t 0.2, albedo 0.9,
     hg g = 0.5) that fills a null sphere of radius 6 (the sensor refers to the fog, so camera
     rays start in it); inside, a floor, a diffuse sphere, a point light and a small area
     light; outside, a constant environment seen through the fog. Shadow rays from the point
     light cross the fog only (emitter sampling is its only way). volpath, unbounded depth.
     test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="volpath"/>
    <medium type="homogeneous" id="fog">
        <float name="sigma_t" value="0.2"/>
        <float name="albedo" value="0.9"/>
        <phase type="hg"><float name="g" value="0.5"/></phase>
    </medium>
    <sensor type="perspective">
        <float name="fov" value="50"/>
        <transform name="to_world"><lookat origin="0, 1, 4" target="0, 0, 0" up="0, 1, 0"/></transform>
        <ref id="fog"/>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/><integer name="height" value="64"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
    <emitter type="point"><point name="position" x="1" y="1.5" z="0.5"/><rgb name="intensity" value="4"/></emitter>
    <shape type="sphere">
        <float name="radius" value="6"/>
        <bsdf type="null"/>
        <ref name="interior" id="fog"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="90"/><translate x="-1.2" y="2" z="-0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="6"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3.5"/><rotate x="1" angle="-90"/><translate y="-0.8"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" x="0" y="-0.2" z="0"/><float name="radius" value="0.6"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.8"/></bsdf>
    </shape>
</scene>
