<?xml version="1.0" encoding="UTF-8"?>
<!--
  cml2x3d.xsl: CML to X3D in the classic ProtoInstance profile, the same scene that
  shaderx3d cml2x3d with profile classic writes (tests/x3d/xslt_test.cpp compares the two
  canonically on every CML file of the shared data and on our CML of every PDB file).

  XSLT 1.0 only, no extension functions: it runs in xsltproc and in the browser's
  XSLTProcessor. The one piece of arithmetic XPath 1.0 lacks, the square root, is a Newton
  iteration (template sqrt). Bonds need no trigonometry: a half bond is rotated from +y onto
  its direction by a half turn about the bisector of the two.

  Parameters: name (the input's file name, the title when the molecule has none), style
  (ball-and-stick, spacefill, sticks), title.

  Input: CML 2 (ours, Open Babel's element form, with or without the CML namespace) and
  CML 1 (<float builtin="x3">, <string builtin="elementType">, <string builtin="atomRef">).
  The first <molecule> with an <atomArray> is converted, and of it the first model (our
  sx:model). The bonds are the ones the CML states (bondArray); a CML without bonds gets
  none, as shaderx3d cml2x3d does (see src/x3d/README.md).
  Not handled here (the C++ path handles them): the array form (atomArray atomID="..."
  x3="..." and bondArray atomRef1="..."), fractional coordinates, xyz3, wireframe,
  labels and levels of quality. The sheet stops with a message for the array form and
  fractional coordinates rather than writing a wrong scene.
-->
<xsl:stylesheet version="1.0" xmlns:xsl="http://www.w3.org/1999/XSL/Transform">
  <xsl:output method="xml" encoding="UTF-8" indent="yes"
              doctype-public="ISO//Web3D//DTD X3D 4.0//EN"
              doctype-system="https://www.web3d.org/specifications/x3d-4.0.dtd"
              cdata-section-elements="ShaderPart"/>

  <xsl:param name="name" select="'molecule.cml'"/>
  <xsl:param name="style" select="'ball-and-stick'"/>
  <xsl:param name="title" select="''"/>

  <xsl:variable name="lc" select="'abcdefghijklmnopqrstuvwxyz'"/>
  <xsl:variable name="uc" select="'ABCDEFGHIJKLMNOPQRSTUVWXYZ'"/>
  <!-- Van der Waals radii (Angstrom) by upper-case symbol: src/chem/elements.cpp's table
       (the test checks that they agree). -->
  <xsl:variable name="vdw" select="'|X:2|H:1.1|HE:1.4|LI:1.82|BE:1.53|B:1.92|C:1.7|N:1.55|O:1.52|F:1.47|NE:1.54|NA:2.27|MG:1.73|AL:1.84|SI:2.1|P:1.8|S:1.8|CL:1.75|AR:1.88|K:2.75|CA:2.31|SC:2|TI:2|V:2|CR:2|MN:2|FE:2|CO:2|NI:1.63|CU:1.4|ZN:1.39|GA:1.87|GE:2.11|AS:1.85|SE:1.9|BR:1.85|KR:2.02|RB:3.03|SR:2.49|Y:2|ZR:2|NB:2|MO:2|TC:2|RU:2|RH:2|PD:1.63|AG:1.72|CD:1.58|IN:1.93|SN:2.17|SB:2.06|TE:2.06|I:1.98|XE:2.16|CS:3.43|BA:2.68|LA:2|CE:2|PR:2|ND:2|PM:2|SM:2|EU:2|GD:2|TB:2|DY:2|HO:2|ER:2|TM:2|YB:2|LU:2|HF:2|TA:2|W:2|RE:2|OS:2|IR:2|PT:1.75|AU:1.66|HG:1.55|TL:1.96|PB:2.02|BI:2.07|PO:1.97|AT:2.02|RN:2.2|FR:3.48|RA:2.83|AC:2|TH:2|PA:2|U:1.86|NP:2|PU:2|AM:2|CM:2|BK:2|CF:2|ES:2|FM:2|MD:2|NO:2|LR:2|RF:2|DB:2|SG:2|BH:2|HS:2|MT:2|DS:2|RG:2|CN:2|NH:2|FL:2|MC:2|LV:2|TS:2|OG:2|D:1.1|'"/>

  <xsl:variable name="bondRadius">
    <xsl:choose>
      <xsl:when test="$style = 'sticks'">0.18</xsl:when>
      <xsl:otherwise>0.12</xsl:otherwise>
    </xsl:choose>
  </xsl:variable>

  <xsl:key name="atom" match="*[local-name()='atom']" use="@id"/>

  <xsl:variable name="mol" select="(//*[local-name()='molecule'][*[local-name()='atomArray']])[1]"/>
  <xsl:variable name="molId" select="generate-id($mol)"/>
  <xsl:variable name="all" select="$mol/*[local-name()='atomArray']/*[local-name()='atom']"/>
  <xsl:variable name="firstModel" select="string($all[1]/@*[local-name()='model'])"/>
  <xsl:variable name="atoms" select="$all[string(@*[local-name()='model']) = $firstModel]"/>
  <!-- Atom ids a1, a2, ... in order (ours and Open Babel's): the index is in the id. -->
  <xsl:variable name="sequential" select="not($all[not(@id = concat('a', position()))])"/>
  <xsl:variable name="bonds"
                select="$mol/*[local-name()='bondArray']/*[local-name()='bond']"/>

  <xsl:variable name="moleculeTitle">
    <xsl:choose>
      <xsl:when test="$title != ''"><xsl:value-of select="$title"/></xsl:when>
      <xsl:when test="string($mol/@title) != ''"><xsl:value-of select="$mol/@title"/></xsl:when>
      <xsl:otherwise><xsl:value-of select="$name"/></xsl:otherwise>
    </xsl:choose>
  </xsl:variable>

  <!-- The atom shader: the SLC's GLSL ES 3.00 of shaders/atom/atom_vert.cg and atom_frag.cg,
       as src/x3d/molecule_scene.cpp embeds it (SX3D_UPDATE_XSL=1 test_x3d rewrites these
       two sections from the library). -->
  <!-- BEGIN atom shader -->
  <xsl:variable name="vertexShader"><![CDATA[#version 300 es
// converted by SLC from cg (vertex)
out vec4 v_TEXCOORD0;
out vec4 v_TEXCOORD1;
uniform mat4 x3d_ModelViewMatrix;
in vec3 x3d_Normal;
uniform mat3 x3d_NormalMatrix;
uniform mat4 x3d_ProjectionMatrix;
in vec4 x3d_Vertex;
// Atom shader, vertex program (Cg, vp30 style).
// The uniform names are the dissertation's: modelViewProjection, model, modelIT and
// viewPosition. The converter binds them to the X3D browser's matrices; under that binding
// "model space" is eye space and viewPosition is the origin.
void main_entry(vec4 position, vec3 normal, out vec4 oPosition, out vec3 oWorldPos, out vec3 oNormal)
{
  oPosition = x3d_ProjectionMatrix * x3d_ModelViewMatrix * position;
  oWorldPos = (x3d_ModelViewMatrix * position).xyz;
  oNormal = (mat4(x3d_NormalMatrix) * vec4(normal, 0.0)).xyz;
}
void main()
{
  vec4 position_;
  position_ = x3d_Vertex;
  vec3 normal_;
  normal_ = x3d_Normal;
  vec4 oPosition_;
  vec3 oWorldPos_;
  vec3 oNormal_;
  main_entry(position_, normal_, oPosition_, oWorldPos_, oNormal_);
  gl_Position = oPosition_;
  v_TEXCOORD0 = vec4(oWorldPos_, 1.0);
  v_TEXCOORD1 = vec4(oNormal_, 1.0);
}
]]></xsl:variable>
  <xsl:variable name="fragmentShader"><![CDATA[#version 300 es
// converted by SLC from cg (fragment)
precision highp float;
in vec4 v_TEXCOORD0;
in vec4 v_TEXCOORD1;
uniform vec3 lightPosition;
uniform vec3 baseColor;
uniform float Ka;
uniform float Kd;
uniform float Ks;
uniform float phongN;
uniform float transparency;
out vec4 fragColor;
// Atom shader, fragment program (Cg, fp30 style): Blinn-Phong with a white highlight.
void main_entry(vec3 worldPos, vec3 normal, out vec4 oColor)
{
  vec3 N = normalize(normal);
  vec3 L = normalize(lightPosition - worldPos);
  vec3 V = normalize(vec3(0.0) - worldPos);
  vec3 H = normalize(L + V);
  float diffuse = max(dot(N, L), 0.0);
  float specular = diffuse > 0.0 ? pow(max(dot(N, H), 0.0), phongN) : 0.0;
  vec3 color = baseColor * (Ka + Kd * diffuse) + Ks * specular;
  oColor = vec4(color, 1.0 - transparency);
}
void main()
{
  vec3 worldPos_;
  worldPos_ = v_TEXCOORD0.xyz;
  vec3 normal_;
  normal_ = v_TEXCOORD1.xyz;
  vec4 oColor_;
  main_entry(worldPos_, normal_, oColor_);
  fragColor = oColor_;
}
]]></xsl:variable>
  <!-- END atom shader -->

  <xsl:template match="/">
    <xsl:if test="not($mol)">
      <xsl:message terminate="yes">cml2x3d.xsl: expected a molecule with an atomArray</xsl:message>
    </xsl:if>
    <xsl:if test="$mol/*[local-name()='atomArray'][@atomID or @elementType or *[@builtin='atomId' or @builtin='atomID']]
                  or $mol/*[local-name()='bondArray'][@atomRef1]">
      <xsl:message terminate="yes">cml2x3d.xsl: the CML array form (atomArray atomID=..., bondArray atomRef1=...) is not handled by the XSLT; use shaderx3d cml2x3d</xsl:message>
    </xsl:if>
    <xsl:if test="$atoms[not(@x3 or *[@builtin='x3'] or @x2 or *[@builtin='x2'])]">
      <xsl:message terminate="yes">cml2x3d.xsl: an atom without x3/y3/z3 or x2/y2 coordinates (fractional and xyz3 coordinates are not handled by the XSLT)</xsl:message>
    </xsl:if>
    <X3D profile="Immersive" version="4.0"
         xsd:noNamespaceSchemaLocation="https://www.web3d.org/specifications/x3d-4.0.xsd"
         xmlns:xsd="http://www.w3.org/2001/XMLSchema-instance">
      <head>
        <component name="Shaders" level="1"/>
        <meta name="title" content="{$moleculeTitle}"/>
        <meta name="generator" content="shaderx3d cml2x3d"/>
        <meta name="description"
              content="style {$style}, profile classic, {count($atoms)} atoms"/>
      </head>
      <Scene>
        <WorldInfo title="{$moleculeTitle}"/>
        <NavigationInfo type='"EXAMINE" "ANY"'/>
        <xsl:call-template name="viewpoint"/>
        <!-- One prototype per element class, in the order the classes first appear. -->
        <xsl:for-each select="$atoms[translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc) = 'C'][1] | $atoms[translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc) = 'N'][1]
                              | $atoms[translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc) = 'O'][1]
                              | $atoms[translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc) = 'H' or translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc) = 'D'][1]
                              | $atoms[translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc) = 'P'][1] | $atoms[translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc) = 'S'][1]
                              | $atoms[not(contains('|C|N|O|H|D|P|S|', concat('|', translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc), '|')))][1]">
          <xsl:call-template name="atom-prototype"/>
        </xsl:for-each>
        <xsl:if test="$style != 'spacefill' and $bonds">
          <xsl:call-template name="bond-prototype"/>
        </xsl:if>
        <Group DEF="Molecule">
          <xsl:for-each select="$atoms">
            <xsl:call-template name="atom-instance"/>
          </xsl:for-each>
          <xsl:if test="$style != 'spacefill'">
            <xsl:for-each select="$bonds">
              <xsl:call-template name="bond"/>
            </xsl:for-each>
          </xsl:if>
        </Group>
      </Scene>
    </X3D>
  </xsl:template>

  <!-- Numbers as the C++ writes them: rounded to 0.001 (the C++ rounds half away from
       zero, XPath's round() half up: the compare's tolerance covers the difference). -->
  <xsl:template name="r3">
    <xsl:param name="v"/>
    <xsl:value-of select="round($v * 1000) div 1000"/>
  </xsl:template>

  <!-- Square root by Newton's iteration (XPath 1.0 has none). -->
  <xsl:template name="sqrt">
    <xsl:param name="x"/>
    <xsl:param name="g" select="($x + 1) div 2"/>
    <xsl:param name="n" select="0"/>
    <xsl:choose>
      <xsl:when test="not($x &gt; 0)">0</xsl:when>
      <xsl:when test="$n &gt; 60 or ($g * $g - $x &lt; 1e-13 * $x and $x - $g * $g &lt; 1e-13 * $x)">
        <xsl:value-of select="$g"/>
      </xsl:when>
      <xsl:otherwise>
        <xsl:call-template name="sqrt">
          <xsl:with-param name="x" select="$x"/>
          <xsl:with-param name="g" select="($g + $x div $g) div 2"/>
          <xsl:with-param name="n" select="$n + 1"/>
        </xsl:call-template>
      </xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <!-- The element's symbol (upper case) and class, for the context atom. -->
  <xsl:template name="class-name">
    <xsl:param name="e" select="translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc)"/>
    <xsl:choose>
      <xsl:when test="$e = 'C'">Carbon</xsl:when>
      <xsl:when test="$e = 'N'">Nitrogen</xsl:when>
      <xsl:when test="$e = 'O'">Oxygen</xsl:when>
      <xsl:when test="$e = 'H' or $e = 'D'">Hydrogen</xsl:when>
      <xsl:when test="$e = 'P'">Phosphorus</xsl:when>
      <xsl:when test="$e = 'S'">Sulphur</xsl:when>
      <xsl:otherwise>Other</xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <xsl:template name="class-colour">
    <xsl:param name="class"/>
    <xsl:choose>
      <xsl:when test="$class = 'Carbon'">0.5 0.5 0.5</xsl:when>
      <xsl:when test="$class = 'Nitrogen'">0.6 0.6 1</xsl:when>
      <xsl:when test="$class = 'Oxygen'">1 0 0</xsl:when>
      <xsl:when test="$class = 'Hydrogen'">0.9 0.9 0.9</xsl:when>
      <xsl:when test="$class = 'Phosphorus'">1 0.65 0</xsl:when>
      <xsl:when test="$class = 'Sulphur'">1 0.8 0.2</xsl:when>
      <xsl:otherwise>0 1 0</xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <!-- The context atom's radius in the style (unrounded). -->
  <xsl:template name="radius">
    <xsl:variable name="e" select="translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc)"/>
    <xsl:variable name="known" select="contains($vdw, concat('|', $e, ':'))"/>
    <xsl:if test="not($known) and $e != 'DU' and $e != 'R' and $e != 'DUMMY'">
      <xsl:message terminate="yes">cml2x3d.xsl: expected an element symbol, found '<xsl:value-of select="$e"/>' (atom <xsl:value-of select="@id"/>)</xsl:message>
    </xsl:if>
    <xsl:variable name="v">
      <xsl:choose>
        <xsl:when test="$known"><xsl:value-of select="number(substring-before(substring-after($vdw, concat('|', translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc), ':')), '|'))"/></xsl:when>
        <xsl:otherwise>2</xsl:otherwise>
      </xsl:choose>
    </xsl:variable>
    <xsl:choose>
      <xsl:when test="$style = 'spacefill'"><xsl:value-of select="$v"/></xsl:when>
      <xsl:when test="$style = 'sticks'">0.18</xsl:when>
      <xsl:otherwise><xsl:value-of select="0.25 * $v"/></xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <xsl:template name="viewpoint">
    <xsl:variable name="minX"><xsl:for-each select="$atoms"><xsl:sort select="number(concat(@x3, *[@builtin='x3'], substring(concat(@x2, *[@builtin='x2']), 1, 1000 * not(@x3 or *[@builtin='x3']))))" data-type="number"/><xsl:if test="position() = 1"><xsl:value-of select="number(concat(@x3, *[@builtin='x3'], substring(concat(@x2, *[@builtin='x2']), 1, 1000 * not(@x3 or *[@builtin='x3']))))"/></xsl:if></xsl:for-each></xsl:variable>
    <xsl:variable name="maxX"><xsl:for-each select="$atoms"><xsl:sort select="number(concat(@x3, *[@builtin='x3'], substring(concat(@x2, *[@builtin='x2']), 1, 1000 * not(@x3 or *[@builtin='x3']))))" data-type="number" order="descending"/><xsl:if test="position() = 1"><xsl:value-of select="number(concat(@x3, *[@builtin='x3'], substring(concat(@x2, *[@builtin='x2']), 1, 1000 * not(@x3 or *[@builtin='x3']))))"/></xsl:if></xsl:for-each></xsl:variable>
    <xsl:variable name="minY"><xsl:for-each select="$atoms"><xsl:sort select="number(concat(@y3, *[@builtin='y3'], substring(concat(@y2, *[@builtin='y2']), 1, 1000 * not(@y3 or *[@builtin='y3']))))" data-type="number"/><xsl:if test="position() = 1"><xsl:value-of select="number(concat(@y3, *[@builtin='y3'], substring(concat(@y2, *[@builtin='y2']), 1, 1000 * not(@y3 or *[@builtin='y3']))))"/></xsl:if></xsl:for-each></xsl:variable>
    <xsl:variable name="maxY"><xsl:for-each select="$atoms"><xsl:sort select="number(concat(@y3, *[@builtin='y3'], substring(concat(@y2, *[@builtin='y2']), 1, 1000 * not(@y3 or *[@builtin='y3']))))" data-type="number" order="descending"/><xsl:if test="position() = 1"><xsl:value-of select="number(concat(@y3, *[@builtin='y3'], substring(concat(@y2, *[@builtin='y2']), 1, 1000 * not(@y3 or *[@builtin='y3']))))"/></xsl:if></xsl:for-each></xsl:variable>
    <xsl:variable name="minZ"><xsl:for-each select="$atoms"><xsl:sort select="number(concat(@z3, *[@builtin='z3'], substring('0', 1, not(@z3 or *[@builtin='z3']))))" data-type="number"/><xsl:if test="position() = 1"><xsl:value-of select="number(concat(@z3, *[@builtin='z3'], substring('0', 1, not(@z3 or *[@builtin='z3']))))"/></xsl:if></xsl:for-each></xsl:variable>
    <xsl:variable name="maxZ"><xsl:for-each select="$atoms"><xsl:sort select="number(concat(@z3, *[@builtin='z3'], substring('0', 1, not(@z3 or *[@builtin='z3']))))" data-type="number" order="descending"/><xsl:if test="position() = 1"><xsl:value-of select="number(concat(@z3, *[@builtin='z3'], substring('0', 1, not(@z3 or *[@builtin='z3']))))"/></xsl:if></xsl:for-each></xsl:variable>
    <!-- The largest radius: the radius grows with the vdW radius in every style. -->
    <xsl:variable name="maxR">
      <xsl:for-each select="$atoms">
        <xsl:sort select="number(substring-before(substring-after($vdw, concat('|', translate(normalize-space(concat(@elementType, *[@builtin='elementType'])), $lc, $uc), ':')), '|'))" data-type="number" order="descending"/>
        <xsl:if test="position() = 1"><xsl:call-template name="radius"/></xsl:if>
      </xsl:for-each>
    </xsl:variable>
    <xsl:variable name="diagonal">
      <xsl:call-template name="sqrt">
        <xsl:with-param name="x" select="($maxX - $minX) * ($maxX - $minX) + ($maxY - $minY) * ($maxY - $minY) + ($maxZ - $minZ) * ($maxZ - $minZ)"/>
      </xsl:call-template>
    </xsl:variable>
    <xsl:variable name="r0" select="$diagonal * 0.5 + $maxR"/>
    <xsl:variable name="r" select="$r0 * number($r0 &gt;= 1) + number($r0 &lt; 1)"/>
    <!-- fieldOfView pi/4 sees a sphere of radius r from r / sin(pi/8). -->
    <xsl:variable name="dist" select="$r div 0.3826834323650898"/>
    <xsl:variable name="cx" select="($minX + $maxX) * 0.5"/>
    <xsl:variable name="cy" select="($minY + $maxY) * 0.5"/>
    <xsl:variable name="cz" select="($minZ + $maxZ) * 0.5"/>
    <Viewpoint description="Molecule">
      <xsl:attribute name="position">
        <xsl:call-template name="r3"><xsl:with-param name="v" select="$cx"/></xsl:call-template>
        <xsl:text> </xsl:text>
        <xsl:call-template name="r3"><xsl:with-param name="v" select="$cy"/></xsl:call-template>
        <xsl:text> </xsl:text>
        <xsl:call-template name="r3"><xsl:with-param name="v" select="$cz + $dist"/></xsl:call-template>
      </xsl:attribute>
      <xsl:attribute name="centerOfRotation">
        <xsl:call-template name="r3"><xsl:with-param name="v" select="$cx"/></xsl:call-template>
        <xsl:text> </xsl:text>
        <xsl:call-template name="r3"><xsl:with-param name="v" select="$cy"/></xsl:call-template>
        <xsl:text> </xsl:text>
        <xsl:call-template name="r3"><xsl:with-param name="v" select="$cz"/></xsl:call-template>
      </xsl:attribute>
    </Viewpoint>
  </xsl:template>

  <!-- The shader's interface fields with their defaults (baseColor: the class colour). -->
  <xsl:template name="shader-interface">
    <xsl:param name="colour"/>
    <field accessType="inputOutput" name="baseColor" type="SFColor" value="{$colour}"/>
    <field accessType="inputOutput" name="Ka" type="SFFloat" value="0.2"/>
    <field accessType="inputOutput" name="Kd" type="SFFloat" value="0.7"/>
    <field accessType="inputOutput" name="Ks" type="SFFloat" value="0.5"/>
    <field accessType="inputOutput" name="phongN" type="SFFloat" value="32"/>
    <field accessType="inputOutput" name="transparency" type="SFFloat" value="0"/>
    <field accessType="inputOutput" name="lightPosition" type="SFVec3f" value="5 5 10"/>
  </xsl:template>

  <!-- Appearance { Material; ComposedShader } with everything connected to the prototype. -->
  <xsl:template name="shader-appearance">
    <Appearance>
      <Material>
        <IS>
          <connect nodeField="diffuseColor" protoField="baseColor"/>
          <connect nodeField="transparency" protoField="transparency"/>
        </IS>
      </Material>
      <ComposedShader language="GLSL">
        <field accessType="inputOutput" name="baseColor" type="SFColor"/>
        <field accessType="inputOutput" name="Ka" type="SFFloat"/>
        <field accessType="inputOutput" name="Kd" type="SFFloat"/>
        <field accessType="inputOutput" name="Ks" type="SFFloat"/>
        <field accessType="inputOutput" name="phongN" type="SFFloat"/>
        <field accessType="inputOutput" name="transparency" type="SFFloat"/>
        <field accessType="inputOutput" name="lightPosition" type="SFVec3f"/>
        <IS>
          <connect nodeField="baseColor" protoField="baseColor"/>
          <connect nodeField="Ka" protoField="Ka"/>
          <connect nodeField="Kd" protoField="Kd"/>
          <connect nodeField="Ks" protoField="Ks"/>
          <connect nodeField="phongN" protoField="phongN"/>
          <connect nodeField="transparency" protoField="transparency"/>
          <connect nodeField="lightPosition" protoField="lightPosition"/>
        </IS>
        <!-- A data: URL, as X_ITE requires of inline shader text. -->
        <ShaderPart type="VERTEX"><xsl:value-of select="concat('data:x-shader/x-vertex,', $vertexShader)"/></ShaderPart>
        <ShaderPart type="FRAGMENT"><xsl:value-of select="concat('data:x-shader/x-fragment,', $fragmentShader)"/></ShaderPart>
      </ComposedShader>
    </Appearance>
  </xsl:template>

  <!-- The prototype of the context atom's class, its default radius that atom's. -->
  <xsl:template name="atom-prototype">
    <xsl:variable name="class"><xsl:call-template name="class-name"/></xsl:variable>
    <xsl:variable name="radius"><xsl:call-template name="radius"/></xsl:variable>
    <ProtoDeclare name="{$class}">
      <ProtoInterface>
        <field accessType="inputOutput" name="position" type="SFVec3f" value="0 0 0"/>
        <field accessType="initializeOnly" name="radius" type="SFFloat">
          <xsl:attribute name="value">
            <xsl:call-template name="r3"><xsl:with-param name="v" select="$radius"/></xsl:call-template>
          </xsl:attribute>
        </field>
        <field accessType="inputOutput" name="info" type="MFString" value=""/>
        <xsl:call-template name="shader-interface">
          <xsl:with-param name="colour">
            <xsl:call-template name="class-colour">
              <xsl:with-param name="class" select="$class"/>
            </xsl:call-template>
          </xsl:with-param>
        </xsl:call-template>
      </ProtoInterface>
      <ProtoBody>
        <Transform>
          <IS>
            <connect nodeField="translation" protoField="position"/>
          </IS>
          <MetadataString containerField="metadata" name="atom">
            <IS>
              <connect nodeField="value" protoField="info"/>
            </IS>
          </MetadataString>
          <Shape>
            <xsl:call-template name="shader-appearance"/>
            <Sphere>
              <IS>
                <connect nodeField="radius" protoField="radius"/>
              </IS>
            </Sphere>
          </Shape>
        </Transform>
      </ProtoBody>
    </ProtoDeclare>
  </xsl:template>

  <xsl:template name="bond-prototype">
    <ProtoDeclare name="Bond">
      <ProtoInterface>
        <field accessType="inputOutput" name="position" type="SFVec3f" value="0 0 0"/>
        <field accessType="inputOutput" name="rotation" type="SFRotation" value="0 0 1 0"/>
        <field accessType="initializeOnly" name="length" type="SFFloat" value="1"/>
        <field accessType="initializeOnly" name="radius" type="SFFloat" value="{$bondRadius}"/>
        <xsl:call-template name="shader-interface">
          <xsl:with-param name="colour" select="'0 1 0'"/>
        </xsl:call-template>
      </ProtoInterface>
      <ProtoBody>
        <Transform>
          <IS>
            <connect nodeField="translation" protoField="position"/>
            <connect nodeField="rotation" protoField="rotation"/>
          </IS>
          <Shape>
            <xsl:call-template name="shader-appearance"/>
            <Cylinder bottom="false" top="false">
              <IS>
                <connect nodeField="height" protoField="length"/>
                <connect nodeField="radius" protoField="radius"/>
              </IS>
            </Cylinder>
          </Shape>
        </Transform>
      </ProtoBody>
    </ProtoDeclare>
  </xsl:template>

  <!-- An MFString element: in double quotes, with " and \ escaped. -->
  <xsl:template name="quoted">
    <xsl:param name="s"/>
    <xsl:text>"</xsl:text>
    <xsl:call-template name="escape"><xsl:with-param name="s" select="$s"/></xsl:call-template>
    <xsl:text>"</xsl:text>
  </xsl:template>
  <xsl:template name="escape">
    <xsl:param name="s"/>
    <xsl:choose>
      <xsl:when test="contains($s, '\') or contains($s, '&quot;')">
        <xsl:variable name="c" select="substring($s, 1, 1)"/>
        <xsl:if test="$c = '\' or $c = '&quot;'">\</xsl:if>
        <xsl:value-of select="$c"/>
        <xsl:call-template name="escape">
          <xsl:with-param name="s" select="substring($s, 2)"/>
        </xsl:call-template>
      </xsl:when>
      <xsl:otherwise><xsl:value-of select="$s"/></xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <xsl:template name="atom-instance">
    <xsl:variable name="class"><xsl:call-template name="class-name"/></xsl:variable>
    <xsl:variable name="radius"><xsl:call-template name="radius"/></xsl:variable>
    <xsl:variable name="serial" select="@*[local-name()='serial']"/>
    <ProtoInstance name="{$class}">
      <fieldValue name="position">
        <xsl:attribute name="value">
          <xsl:call-template name="r3"><xsl:with-param name="v" select="number(concat(@x3, *[@builtin='x3'], substring(concat(@x2, *[@builtin='x2']), 1, 1000 * not(@x3 or *[@builtin='x3']))))"/></xsl:call-template>
          <xsl:text> </xsl:text>
          <xsl:call-template name="r3"><xsl:with-param name="v" select="number(concat(@y3, *[@builtin='y3'], substring(concat(@y2, *[@builtin='y2']), 1, 1000 * not(@y3 or *[@builtin='y3']))))"/></xsl:call-template>
          <xsl:text> </xsl:text>
          <xsl:call-template name="r3"><xsl:with-param name="v" select="number(concat(@z3, *[@builtin='z3'], substring('0', 1, not(@z3 or *[@builtin='z3']))))"/></xsl:call-template>
        </xsl:attribute>
      </fieldValue>
      <fieldValue name="radius">
        <xsl:attribute name="value">
          <xsl:call-template name="r3"><xsl:with-param name="v" select="$radius"/></xsl:call-template>
        </xsl:attribute>
      </fieldValue>
      <!-- Picking info: serial, name, residue, chain (ours: the PDB fields; others: the
           ordinal and the id when it is short). -->
      <fieldValue name="info">
        <xsl:attribute name="value">
          <xsl:choose>
            <xsl:when test="$serial">
              <xsl:variable name="res" select="substring(@*[local-name()='resName'], 1, 7)"/>
              <xsl:variable name="seq" select="number(concat('0', substring('0', 1, not(@*[local-name()='resSeq'])), @*[local-name()='resSeq']))"/>
              <xsl:call-template name="quoted"><xsl:with-param name="s" select="normalize-space($serial)"/></xsl:call-template>
              <xsl:text> </xsl:text>
              <xsl:call-template name="quoted"><xsl:with-param name="s" select="substring(@*[local-name()='name'], 1, 7)"/></xsl:call-template>
              <xsl:text> </xsl:text>
              <xsl:call-template name="quoted">
                <xsl:with-param name="s">
                  <xsl:value-of select="$res"/>
                  <xsl:if test="$res != '' or $seq != 0">
                    <xsl:value-of select="concat(' ', $seq, substring(@*[local-name()='iCode'], 1, 1))"/>
                  </xsl:if>
                </xsl:with-param>
              </xsl:call-template>
              <xsl:text> </xsl:text>
              <xsl:call-template name="quoted"><xsl:with-param name="s" select="substring(@*[local-name()='chain'], 1, 7)"/></xsl:call-template>
            </xsl:when>
            <xsl:otherwise>
              <xsl:value-of select="concat('&quot;', position(), '&quot; ')"/>
              <xsl:call-template name="quoted">
                <xsl:with-param name="s" select="substring(@id, 1, 7 * number(string-length(@id) &lt; 8))"/>
              </xsl:call-template>
              <xsl:text> "" ""</xsl:text>
            </xsl:otherwise>
          </xsl:choose>
        </xsl:attribute>
      </fieldValue>
    </ProtoInstance>
  </xsl:template>

  <!-- An atom's index in the molecule, for ordering a bond's two ends as the C++ does. -->
  <xsl:template name="index">
    <xsl:choose>
      <xsl:when test="$sequential"><xsl:value-of select="substring(@id, 2)"/></xsl:when>
      <xsl:otherwise><xsl:value-of select="count(preceding::*[local-name()='atom'])"/></xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <!-- One bond (the context node): half cylinders in the two atoms' class colours, two or
       three parallel pairs for double (and aromatic) and triple bonds in ball-and-stick. -->
  <xsl:template name="bond">
    <xsl:variable name="refs" select="normalize-space(concat(@*[local-name()='atomRefs2'], @*[local-name()='atomsRefs2']))"/>
    <xsl:variable name="r1">
      <xsl:choose>
        <xsl:when test="$refs != ''"><xsl:value-of select="substring-before(concat($refs, ' '), ' ')"/></xsl:when>
        <xsl:otherwise><xsl:value-of select="normalize-space(*[@builtin='atomRef' or @builtin='atomRefs2'][1])"/></xsl:otherwise>
      </xsl:choose>
    </xsl:variable>
    <xsl:variable name="r2">
      <xsl:choose>
        <xsl:when test="$refs != ''"><xsl:value-of select="substring-after($refs, ' ')"/></xsl:when>
        <xsl:otherwise><xsl:value-of select="normalize-space(*[@builtin='atomRef' or @builtin='atomRefs2'][2])"/></xsl:otherwise>
      </xsl:choose>
    </xsl:variable>
    <xsl:variable name="o" select="normalize-space(concat(@order, *[@builtin='order']))"/>
    <xsl:variable name="a1" select="key('atom', $r1)[generate-id(../..) = $molId][string(@*[local-name()='model']) = $firstModel]"/>
    <xsl:variable name="a2" select="key('atom', $r2)[generate-id(../..) = $molId][string(@*[local-name()='model']) = $firstModel]"/>
    <xsl:if test="$a1 and $a2 and $r1 != $r2">
      <xsl:variable name="i1"><xsl:for-each select="$a1[1]"><xsl:call-template name="index"/></xsl:for-each></xsl:variable>
      <xsl:variable name="i2"><xsl:for-each select="$a2[1]"><xsl:call-template name="index"/></xsl:for-each></xsl:variable>
      <xsl:variable name="k">
        <xsl:choose>
          <xsl:when test="$style = 'sticks'">1</xsl:when>
          <xsl:when test="$o = '2' or $o = 'D' or $o = 'd' or $o = 'A' or $o = 'a' or $o = '5' or $o = '1.5'">2</xsl:when>
          <xsl:when test="$o = '3' or $o = 'T' or $o = 't'">3</xsl:when>
          <xsl:otherwise>1</xsl:otherwise>
        </xsl:choose>
      </xsl:variable>
      <xsl:choose>
        <xsl:when test="number($i1) &lt; number($i2)">
          <xsl:call-template name="bond-between">
            <xsl:with-param name="p" select="$a1[1]"/>
            <xsl:with-param name="q" select="$a2[1]"/>
            <xsl:with-param name="k" select="number($k)"/>
          </xsl:call-template>
        </xsl:when>
        <xsl:otherwise>
          <xsl:call-template name="bond-between">
            <xsl:with-param name="p" select="$a2[1]"/>
            <xsl:with-param name="q" select="$a1[1]"/>
            <xsl:with-param name="k" select="number($k)"/>
          </xsl:call-template>
        </xsl:otherwise>
      </xsl:choose>
    </xsl:if>
  </xsl:template>

  <xsl:template name="bond-between">
    <xsl:param name="p"/>
    <xsl:param name="q"/>
    <xsl:param name="k"/>
    <xsl:variable name="x1"><xsl:for-each select="$p"><xsl:value-of select="number(concat(@x3, *[@builtin='x3'], substring(concat(@x2, *[@builtin='x2']), 1, 1000 * not(@x3 or *[@builtin='x3']))))"/></xsl:for-each></xsl:variable>
    <xsl:variable name="y1"><xsl:for-each select="$p"><xsl:value-of select="number(concat(@y3, *[@builtin='y3'], substring(concat(@y2, *[@builtin='y2']), 1, 1000 * not(@y3 or *[@builtin='y3']))))"/></xsl:for-each></xsl:variable>
    <xsl:variable name="z1"><xsl:for-each select="$p"><xsl:value-of select="number(concat(@z3, *[@builtin='z3'], substring('0', 1, not(@z3 or *[@builtin='z3']))))"/></xsl:for-each></xsl:variable>
    <xsl:variable name="x2"><xsl:for-each select="$q"><xsl:value-of select="number(concat(@x3, *[@builtin='x3'], substring(concat(@x2, *[@builtin='x2']), 1, 1000 * not(@x3 or *[@builtin='x3']))))"/></xsl:for-each></xsl:variable>
    <xsl:variable name="y2"><xsl:for-each select="$q"><xsl:value-of select="number(concat(@y3, *[@builtin='y3'], substring(concat(@y2, *[@builtin='y2']), 1, 1000 * not(@y3 or *[@builtin='y3']))))"/></xsl:for-each></xsl:variable>
    <xsl:variable name="z2"><xsl:for-each select="$q"><xsl:value-of select="number(concat(@z3, *[@builtin='z3'], substring('0', 1, not(@z3 or *[@builtin='z3']))))"/></xsl:for-each></xsl:variable>
    <xsl:variable name="dx" select="$x2 - $x1"/>
    <xsl:variable name="dy" select="$y2 - $y1"/>
    <xsl:variable name="dz" select="$z2 - $z1"/>
    <xsl:variable name="len">
      <xsl:call-template name="sqrt"><xsl:with-param name="x" select="$dx * $dx + $dy * $dy + $dz * $dz"/></xsl:call-template>
    </xsl:variable>
    <xsl:if test="$len &gt;= 0.0001">
      <xsl:variable name="ux" select="$dx div $len"/>
      <xsl:variable name="uy" select="$dy div $len"/>
      <xsl:variable name="uz" select="$dz div $len"/>
      <!-- A unit vector perpendicular to the bond: dir x z, or dir x y when dir is along z. -->
      <xsl:variable name="n1">
        <xsl:call-template name="sqrt"><xsl:with-param name="x" select="$uy * $uy + $ux * $ux"/></xsl:call-template>
      </xsl:variable>
      <xsl:variable name="alongZ" select="$n1 &lt; 0.001"/>
      <xsl:variable name="n2">
        <xsl:call-template name="sqrt"><xsl:with-param name="x" select="$uz * $uz + $ux * $ux"/></xsl:call-template>
      </xsl:variable>
      <xsl:variable name="px">
        <xsl:choose>
          <xsl:when test="$alongZ"><xsl:value-of select="0 - $uz div $n2"/></xsl:when>
          <xsl:otherwise><xsl:value-of select="$uy div $n1"/></xsl:otherwise>
        </xsl:choose>
      </xsl:variable>
      <xsl:variable name="py">
        <xsl:choose>
          <xsl:when test="$alongZ">0</xsl:when>
          <xsl:otherwise><xsl:value-of select="0 - $ux div $n1"/></xsl:otherwise>
        </xsl:choose>
      </xsl:variable>
      <xsl:variable name="pz">
        <xsl:choose>
          <xsl:when test="$alongZ"><xsl:value-of select="$ux div $n2"/></xsl:when>
          <xsl:otherwise>0</xsl:otherwise>
        </xsl:choose>
      </xsl:variable>
      <xsl:variable name="c1">
        <xsl:for-each select="$p"><xsl:call-template name="class-name"/></xsl:for-each>
      </xsl:variable>
      <xsl:variable name="c2">
        <xsl:for-each select="$q"><xsl:call-template name="class-name"/></xsl:for-each>
      </xsl:variable>
      <xsl:variable name="colour1">
        <xsl:call-template name="class-colour"><xsl:with-param name="class" select="$c1"/></xsl:call-template>
      </xsl:variable>
      <xsl:variable name="colour2">
        <xsl:call-template name="class-colour"><xsl:with-param name="class" select="$c2"/></xsl:call-template>
      </xsl:variable>
      <xsl:call-template name="strands">
        <xsl:with-param name="j" select="0"/>
        <xsl:with-param name="k" select="$k"/>
        <xsl:with-param name="x1" select="number($x1)"/>
        <xsl:with-param name="y1" select="number($y1)"/>
        <xsl:with-param name="z1" select="number($z1)"/>
        <xsl:with-param name="x2" select="number($x2)"/>
        <xsl:with-param name="y2" select="number($y2)"/>
        <xsl:with-param name="z2" select="number($z2)"/>
        <xsl:with-param name="ux" select="$ux"/>
        <xsl:with-param name="uy" select="$uy"/>
        <xsl:with-param name="uz" select="$uz"/>
        <xsl:with-param name="px" select="number($px)"/>
        <xsl:with-param name="py" select="number($py)"/>
        <xsl:with-param name="pz" select="number($pz)"/>
        <xsl:with-param name="len" select="number($len)"/>
        <xsl:with-param name="colour1" select="string($colour1)"/>
        <xsl:with-param name="colour2" select="string($colour2)"/>
      </xsl:call-template>
    </xsl:if>
  </xsl:template>

  <!-- Strand j of k: both halves, offset sideways by (j - (k-1)/2) * 1.5 bond radii. -->
  <xsl:template name="strands">
    <xsl:param name="j"/>
    <xsl:param name="k"/>
    <xsl:param name="x1"/><xsl:param name="y1"/><xsl:param name="z1"/>
    <xsl:param name="x2"/><xsl:param name="y2"/><xsl:param name="z2"/>
    <xsl:param name="ux"/><xsl:param name="uy"/><xsl:param name="uz"/>
    <xsl:param name="px"/><xsl:param name="py"/><xsl:param name="pz"/>
    <xsl:param name="len"/>
    <xsl:param name="colour1"/>
    <xsl:param name="colour2"/>
    <xsl:if test="$j &lt; $k">
      <xsl:variable name="off" select="($j - ($k - 1) * 0.5) * $bondRadius * 1.5"/>
      <xsl:variable name="mx" select="($x1 + $x2) * 0.5 + $px * $off"/>
      <xsl:variable name="my" select="($y1 + $y2) * 0.5 + $py * $off"/>
      <xsl:variable name="mz" select="($z1 + $z2) * 0.5 + $pz * $off"/>
      <xsl:call-template name="half">
        <xsl:with-param name="cx" select="($x1 + $px * $off + $mx) * 0.5"/>
        <xsl:with-param name="cy" select="($y1 + $py * $off + $my) * 0.5"/>
        <xsl:with-param name="cz" select="($z1 + $pz * $off + $mz) * 0.5"/>
        <xsl:with-param name="ux" select="$ux"/>
        <xsl:with-param name="uy" select="$uy"/>
        <xsl:with-param name="uz" select="$uz"/>
        <xsl:with-param name="len" select="$len * 0.5"/>
        <xsl:with-param name="k" select="$k"/>
        <xsl:with-param name="colour" select="$colour1"/>
      </xsl:call-template>
      <xsl:call-template name="half">
        <xsl:with-param name="cx" select="($x2 + $px * $off + $mx) * 0.5"/>
        <xsl:with-param name="cy" select="($y2 + $py * $off + $my) * 0.5"/>
        <xsl:with-param name="cz" select="($z2 + $pz * $off + $mz) * 0.5"/>
        <xsl:with-param name="ux" select="0 - $ux"/>
        <xsl:with-param name="uy" select="0 - $uy"/>
        <xsl:with-param name="uz" select="0 - $uz"/>
        <xsl:with-param name="len" select="$len * 0.5"/>
        <xsl:with-param name="k" select="$k"/>
        <xsl:with-param name="colour" select="$colour2"/>
      </xsl:call-template>
      <xsl:call-template name="strands">
        <xsl:with-param name="j" select="$j + 1"/>
        <xsl:with-param name="k" select="$k"/>
        <xsl:with-param name="x1" select="$x1"/><xsl:with-param name="y1" select="$y1"/><xsl:with-param name="z1" select="$z1"/>
        <xsl:with-param name="x2" select="$x2"/><xsl:with-param name="y2" select="$y2"/><xsl:with-param name="z2" select="$z2"/>
        <xsl:with-param name="ux" select="$ux"/><xsl:with-param name="uy" select="$uy"/><xsl:with-param name="uz" select="$uz"/>
        <xsl:with-param name="px" select="$px"/><xsl:with-param name="py" select="$py"/><xsl:with-param name="pz" select="$pz"/>
        <xsl:with-param name="len" select="$len"/>
        <xsl:with-param name="colour1" select="$colour1"/>
        <xsl:with-param name="colour2" select="$colour2"/>
      </xsl:call-template>
    </xsl:if>
  </xsl:template>

  <!-- A half bond: centre, direction (unit), length. The rotation from +y onto the direction
       is a half turn about their bisector (dir + y normalised). -->
  <xsl:template name="half">
    <xsl:param name="cx"/><xsl:param name="cy"/><xsl:param name="cz"/>
    <xsl:param name="ux"/><xsl:param name="uy"/><xsl:param name="uz"/>
    <xsl:param name="len"/>
    <xsl:param name="k"/>
    <xsl:param name="colour"/>
    <xsl:variable name="n">
      <xsl:call-template name="sqrt"><xsl:with-param name="x" select="$ux * $ux + ($uy + 1) * ($uy + 1) + $uz * $uz"/></xsl:call-template>
    </xsl:variable>
    <xsl:variable name="down" select="$n &lt; 0.000001"/>
    <ProtoInstance name="Bond">
      <fieldValue name="position">
        <xsl:attribute name="value">
          <xsl:call-template name="r3"><xsl:with-param name="v" select="$cx"/></xsl:call-template>
          <xsl:text> </xsl:text>
          <xsl:call-template name="r3"><xsl:with-param name="v" select="$cy"/></xsl:call-template>
          <xsl:text> </xsl:text>
          <xsl:call-template name="r3"><xsl:with-param name="v" select="$cz"/></xsl:call-template>
        </xsl:attribute>
      </fieldValue>
      <fieldValue name="rotation">
        <xsl:attribute name="value">
          <xsl:choose>
            <xsl:when test="$down">1 0 0</xsl:when>
            <xsl:otherwise>
              <xsl:call-template name="r3"><xsl:with-param name="v" select="$ux div $n"/></xsl:call-template>
              <xsl:text> </xsl:text>
              <xsl:call-template name="r3"><xsl:with-param name="v" select="($uy + 1) div $n"/></xsl:call-template>
              <xsl:text> </xsl:text>
              <xsl:call-template name="r3"><xsl:with-param name="v" select="$uz div $n"/></xsl:call-template>
            </xsl:otherwise>
          </xsl:choose>
          <xsl:text> 3.1416</xsl:text>
        </xsl:attribute>
      </fieldValue>
      <fieldValue name="length">
        <xsl:attribute name="value">
          <xsl:call-template name="r3"><xsl:with-param name="v" select="$len"/></xsl:call-template>
        </xsl:attribute>
      </fieldValue>
      <xsl:if test="$k &gt; 1">
        <fieldValue name="radius">
          <xsl:attribute name="value">
            <xsl:call-template name="r3"><xsl:with-param name="v" select="$bondRadius * 0.6"/></xsl:call-template>
          </xsl:attribute>
        </fieldValue>
      </xsl:if>
      <fieldValue name="baseColor" value="{$colour}"/>
    </ProtoInstance>
  </xsl:template>

</xsl:stylesheet>
