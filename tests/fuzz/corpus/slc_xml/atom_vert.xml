<?xml version="1.0"?>
<shader version="1" dialect="cg" stage="vertex" entry="main">
    <function name="main" type="void" comment="// Atom shader, vertex program (Cg, vp30 style).
// The uniform names are the dissertation&apos;s: modelViewProjection, model, modelIT and
// viewPosition. The converter binds them to the X3D browser&apos;s matrices; under that binding
// &quot;model space&quot; is eye space and viewPosition is the origin.
">
        <param name="position" type="float4" semantic="POSITION"/>
        <param name="normal" type="float3" semantic="NORMAL"/>
        <param name="modelViewProjection" type="float4x4" storage="uniform"/>
        <param name="model" type="float4x4" storage="uniform"/>
        <param name="modelIT" type="float4x4" storage="uniform"/>
        <param name="oPosition" type="float4" storage="out" semantic="POSITION"/>
        <param name="oWorldPos" type="float3" storage="out" semantic="TEXCOORD0"/>
        <param name="oNormal" type="float3" storage="out" semantic="TEXCOORD1"/>
        <block>
            <expr>
                <op_assign type="float4">
                    <var type="float4" name="oPosition"/>
                    <func_mul type="float4">
                        <var type="float4x4" name="modelViewProjection"/>
                        <var type="float4" name="position"/>
                    </func_mul>
                </op_assign>
            </expr>
            <expr>
                <op_assign type="float3">
                    <var type="float3" name="oWorldPos"/>
                    <swizzle type="float3" components="xyz">
                        <func_mul type="float4">
                            <var type="float4x4" name="model"/>
                            <var type="float4" name="position"/>
                        </func_mul>
                    </swizzle>
                </op_assign>
            </expr>
            <expr>
                <op_assign type="float3">
                    <var type="float3" name="oNormal"/>
                    <swizzle type="float3" components="xyz">
                        <func_mul type="float4">
                            <var type="float4x4" name="modelIT"/>
                            <construct type="float4">
                                <var type="float3" name="normal"/>
                                <literal type="float" value="0.0"/>
                            </construct>
                        </func_mul>
                    </swizzle>
                </op_assign>
            </expr>
        </block>
    </function>
</shader>
