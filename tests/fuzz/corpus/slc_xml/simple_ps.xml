<?xml version="1.0"?>
<shader version="1" dialect="hlsl" stage="fragment" entry="main">
    <global>
        <variable name="baseColor" type="float3" storage="uniform" comment="// Simple (DX9 HLSL, ps_3_0): one flat colour, no lighting: the smallest possible shader pair.
">
            <init>
                <construct type="float3">
                    <literal type="float" value="1.0"/>
                    <literal type="float" value="0.5"/>
                    <literal type="float" value="0.0"/>
                </construct>
            </init>
        </variable>
    </global>
    <function name="main" type="float4" semantic="COLOR">
        <block>
            <return>
                <construct type="float4">
                    <var type="float3" name="baseColor"/>
                    <literal type="float" value="1.0"/>
                </construct>
            </return>
        </block>
    </function>
</shader>
