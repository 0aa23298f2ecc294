<!-- normalmap: wrappers, under a constant environment (radiance 0.25) and an area light at
     a grazing angle from the left.  path max_depth=4.
     top-left:     normalmap (bumps_normal.png, raw) over diffuse, on a rectangle facing the camera
     top-right:    bumpmap (bumps_height.png, raw, scale 0.15) over roughplastic, on a rectangle
     bottom-left:  blendbsdf, weight from ramp.png, diffuse red / roughconductor ggx 0.1, on a sphere
     bottom-right: mask, opacity from holes.png, over twosided diffuse, a rectangle in front
                   of a blue diffuse rectangle. test spp 32 -->
<scene version="3.0.0">
    <default name="spp" value="32"/>
    <integrator type="path"><integer name="max_depth" value="4"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 0, 6.5" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="128"/><integer name="height" value="128"/>
            <string name="component_format" value="float32"/>
        </film>
    </sensor>
    <emitter type="constant"><rgb name="radiance" value="0.25"/></emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.5" y="2"/><rotate y="1" angle="75"/><translate x="-4" y="0.5" z="1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.95"/><translate x="-1.05" y="1.05"/></transform>
        <bsdf type="normalmap">
            <texture type="bitmap" name="normalmap"><string name="filename" value="../assets/bumps_normal.png"/><boolean name="raw" value="true"/></texture>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.95"/><translate x="1.05" y="1.05"/></transform>
        <bsdf type="bumpmap">
            <texture type="bitmap"><string name="filename" value="../assets/bumps_height.png"/><boolean name="raw" value="true"/></texture>
            <float name="scale" value="0.15"/>
            <bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.2, 0.6, 0.3"/><float name="alpha" value="0.2"/></bsdf>
        </bsdf>
    </shape>
    <shape type="sphere"><point name="center" x="-1.05" y="-1.05" z="0"/><float name="radius" value="0.9"/>
        <bsdf type="blendbsdf">
            <texture type="bitmap" name="weight"><string name="filename" value="../assets/ramp.png"/><boolean name="raw" value="true"/></texture>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.15, 0.1"/></bsdf>
            <bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.1"/></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.9"/><rotate y="1" angle="-20"/><translate x="1.05" y="-1.05" z="0.4"/></transform>
        <bsdf type="mask">
            <texture type="bitmap" name="opacity"><string name="filename" value="../assets/holes.png"/><boolean name="raw" value="true"/></texture>
            <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.8, 0.2"/></bsdf></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.95"/><translate x="1.05" y="-1.05" z="-0.5"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.1, 0.2, 0.8"/></bsdf>
    </shape>
</scene>
