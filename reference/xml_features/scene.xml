<!-- xml_features: the XML layer: <default> parameters substituted into attribute
     values ($fov, $deg, $sx, $albedo, $nonzero), id/<ref> for a BSDF used twice and
     for a named texture-less parameter, <include> of another scene file, transform
     <matrix> (row-major 4x4), <scale value="s">, <translate value="x y z">,
     <rotate value="ax ay az" angle>, point value="x, y, z", single-number rgb,
     boolean, integers with $.  Point light + dim constant environment, path
     max_depth=$depth (3).  test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <default name="fov" value="42"/>
    <default name="deg" value="35"/>
    <default name="sx" value="0.9"/>
    <default name="albedo" value="0.75"/>
    <default name="depth" value="3"/>
    <default name="res" value="128"/>
    <integrator type="path">
        <integer name="max_depth" value="$depth"/>
        <boolean name="hide_emitters" value="false"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="$fov"/>
        <string name="fov_axis" value="x"/>
        <transform name="to_world">
            <lookat origin="0, 2.2, 4.5" target="0, 0.4, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <bsdf type="diffuse" id="shared_mat">
        <rgb name="reflectance" value="$albedo"/>
    </bsdf>
    <bsdf type="diffuse" id="floor_mat">
        <rgb name="reflectance" value="0.4 0.45 0.5"/>
    </bsdf>
    <emitter type="point">
        <point name="position" value="1.5, 3.0, 2.0"/>
        <rgb name="intensity" value="25, 22, 18"/>
    </emitter>
    <emitter type="constant"><rgb name="radiance" value="0.15"/></emitter>
    <shape type="rectangle">
        <transform name="to_world">
            <!-- scale 2.5 then rotate x -90 (normal +z -> +y), as one row-major matrix -->
            <matrix value="2.5 0 0 0   0 0 2.5 0   0 -2.5 0 0   0 0 0 1"/>
        </transform>
        <ref id="floor_mat"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale value="0.35"/>
            <rotate value="0, 1, 0" angle="$deg"/>
            <translate value="-0.8 0.35 0"/>
        </transform>
        <ref id="shared_mat"/>
    </shape>
    <include filename="../assets/xml_features_include.xml"/>
</scene>
