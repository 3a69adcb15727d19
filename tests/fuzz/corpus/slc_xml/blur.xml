<?xml version="1.0"?>
<shader version="1" dialect="glsl" stage="fragment" entry="main" glsl-version="110">
    <global>
        <variable name="Blur0" type="sampler2D" storage="uniform" comment="//-------------------------------
//BlurH_ps20.glsl
// Horizontal Gaussian-Blur pass
//-------------------------------
"/>
    </global>
    <global>
        <variable name="pos" type="float2" array="11">
            <init>
                <list type="float2" array="11">
                    <construct type="float2">
                        <op_neg type="int">
                            <literal type="int" value="5"/>
                        </op_neg>
                        <literal type="float" value="0.0"/>
                    </construct>
                    <construct type="float2">
                        <op_neg type="int">
                            <literal type="int" value="4"/>
                        </op_neg>
                        <literal type="float" value="0.0"/>
                    </construct>
                    <construct type="float2">
                        <op_neg type="int">
                            <literal type="int" value="3"/>
                        </op_neg>
                        <literal type="float" value="0.0"/>
                    </construct>
                    <construct type="float2">
                        <op_neg type="int">
                            <literal type="int" value="2"/>
                        </op_neg>
                        <literal type="float" value="0.0"/>
                    </construct>
                    <construct type="float2">
                        <op_neg type="int">
                            <literal type="int" value="1"/>
                        </op_neg>
                        <literal type="float" value="0.0"/>
                    </construct>
                    <construct type="float2">
                        <literal type="float" value="0.0"/>
                        <literal type="float" value="0.0"/>
                    </construct>
                    <construct type="float2">
                        <literal type="float" value="1.0"/>
                        <literal type="float" value="0.0"/>
                    </construct>
                    <construct type="float2">
                        <literal type="float" value="2.0"/>
                        <literal type="float" value="0.0"/>
                    </construct>
                    <construct type="float2">
                        <literal type="float" value="3.0"/>
                        <literal type="float" value="0.0"/>
                    </construct>
                    <construct type="float2">
                        <literal type="float" value="4.0"/>
                        <literal type="float" value="0.0"/>
                    </construct>
                    <construct type="float2">
                        <literal type="float" value="5.0"/>
                        <literal type="float" value="0.0"/>
                    </construct>
                </list>
            </init>
        </variable>
    </global>
    <global>
        <variable name="samples" type="float" array="11" comment="//We use the Normal-gauss distribution formula
//f(x) being the formula, we used f(0.5)-f(-0.5); f(1.5)-f(0.5)...
">
            <init>
                <list type="float" array="11">
                    <literal type="float" value="0.01222447"/>
                    <literal type="float" value="0.02783468"/>
                    <literal type="float" value="0.06559061"/>
                    <literal type="float" value="0.12097757"/>
                    <literal type="float" value="0.17466632"/>
                    <literal type="float" value="0.19741265"/>
                    <literal type="float" value="0.17466632"/>
                    <literal type="float" value="0.12097757"/>
                    <literal type="float" value="0.06559061"/>
                    <literal type="float" value="0.02783468"/>
                    <literal type="float" value="0.01222447"/>
                </list>
            </init>
        </variable>
    </global>
    <function name="main" type="void">
        <block>
            <decl>
                <variable name="retVal" type="float4"/>
            </decl>
            <decl>
                <variable name="sum" type="float4"/>
            </decl>
            <decl>
                <variable name="texcoord" type="float2">
                    <init>
                        <construct type="float2">
                            <index type="float4">
                                <var type="float4" array="8" name="gl_TexCoord"/>
                                <literal type="int" value="0"/>
                            </index>
                        </construct>
                    </init>
                </variable>
            </decl>
            <decl>
                <variable name="i" type="int">
                    <init>
                        <literal type="int" value="0"/>
                    </init>
                </variable>
            </decl>
            <expr>
                <op_assign type="float4" glsl="true">
                    <var type="float4" name="sum"/>
                    <construct type="float4">
                        <literal type="float" value="0.0"/>
                    </construct>
                </op_assign>
            </expr>
            <for>
                <init>
                    <expr>
                        <op_assign type="int" glsl="true">
                            <var type="int" name="i"/>
                            <literal type="int" value="0"/>
                        </op_assign>
                    </expr>
                </init>
                <condition>
                    <op_lt type="bool" glsl="true">
                        <var type="int" name="i"/>
                        <literal type="int" value="11"/>
                    </op_lt>
                </condition>
                <step>
                    <op_postinc type="int">
                        <var type="int" name="i"/>
                    </op_postinc>
                </step>
                <body>
                    <block>
                        <expr>
                            <op_add_assign type="float4" glsl="true">
                                <var type="float4" name="sum"/>
                                <op_mul type="float4" glsl="true">
                                    <func_texture type="float4">
                                        <var type="sampler2D" name="Blur0"/>
                                        <op_add type="float2" glsl="true">
                                            <var type="float2" name="texcoord"/>
                                            <op_mul type="float2" glsl="true">
                                                <index type="float2">
                                                    <var type="float2" array="11" name="pos"/>
                                                    <var type="int" name="i"/>
                                                </index>
                                                <literal type="float" value="0.0100000"/>
                                            </op_mul>
                                        </op_add>
                                    </func_texture>
                                    <index type="float">
                                        <var type="float" array="11" name="samples"/>
                                        <var type="int" name="i"/>
                                    </index>
                                </op_mul>
                            </op_add_assign>
                        </expr>
                    </block>
                </body>
            </for>
            <expr>
                <op_assign type="float4" glsl="true">
                    <var type="float4" name="gl_FragColor"/>
                    <var type="float4" name="sum"/>
                </op_assign>
            </expr>
        </block>
    </function>
</shader>
