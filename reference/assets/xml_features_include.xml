<!-- included by xml_features/scene.xml: a whole <scene> whose children are merged
     into the including scene.  Uses the including file's $-parameters and ids. -->
<scene version="3.0.0">
    <shape type="sphere">
        <point name="center" value="$sx, 0.45, 0.3"/>
        <float name="radius" value="0.45"/>
        <ref id="shared_mat"/>
    </shape>
</scene>
