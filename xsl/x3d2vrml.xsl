<?xml version="1.0" encoding="UTF-8"?>
<!--
  x3d2vrml.xsl: X3D XML encoding to VRML97 (.wrl, "#VRML V2.0 utf8"), as shaderx3d x3d2vrml
  writes it: X3D-only nodes (ComposedShader, ShaderPart, Metadata*) stay as they are, head
  meta become comments. tests/x3d/xslt_test.cpp reads both outputs back with the classic
  reader and compares them canonically.

  XSLT 1.0, no extensions (xsltproc and the browser's XSLTProcessor). The XML encoding does
  not say a field's type, so the sheet decides by the field's name (a table of MF fields and
  of node fields by containerField), by the declared type for field and fieldValue, and by
  the value's text (numbers or not) for the rest. That covers the scenes cml2x3d.xsl and
  shaderx3d cml2x3d write and ordinary X3D; it is not a full X3D to VRML97 converter (the C++
  writer is one: it knows every node type).
-->
<xsl:stylesheet version="1.0" xmlns:xsl="http://www.w3.org/1999/XSL/Transform">
  <xsl:output method="text" encoding="UTF-8"/>

  <!-- Multiple-valued fields (by name) of the node types molecule scenes and common X3D use. -->
  <xsl:variable name="mf" select="'|type|info|string|url|justify|family|range|point|vector|coordIndex|colorIndex|normalIndex|texCoordIndex|color|key|keyValue|translations|rotations|scales|value|children|shaders|parts|skyColor|groundColor|skyAngle|groundAngle|avatarSize|transitionType|length|fieldOfView|'"/>
  <!-- Node types whose default containerField is not children. -->
  <xsl:variable name="containers" select="'|Appearance:appearance|Material:material|ComposedShader:shaders|ShaderPart:parts|Sphere:geometry|Cylinder:geometry|Box:geometry|Cone:geometry|IndexedFaceSet:geometry|IndexedLineSet:geometry|LineSet:geometry|PointSet:geometry|Text:geometry|Coordinate:coord|Color:color|Normal:normal|TextureCoordinate:texCoord|FontStyle:fontStyle|ImageTexture:texture|MetadataString:metadata|MetadataInteger:metadata|MetadataFloat:metadata|MetadataDouble:metadata|MetadataBoolean:metadata|MetadataSet:metadata|'"/>
  <xsl:variable name="access" select="'|inputOutput:exposedField|initializeOnly:field|inputOnly:eventIn|outputOnly:eventOut|'"/>

  <xsl:key name="interface" match="ProtoDeclare/ProtoInterface/field" use="concat(../../@name, '|', @name)"/>
  <!-- Where a comment inside a node goes: by the child node after it (keys, so that a node
       with many children and comments costs no more than a pass over them). -->
  <xsl:key name="before-child" match="*[not(self::ProtoInstance)]/comment()"
      use="generate-id(following-sibling::*[not(self::field or self::IS)][1])"/>
  <!-- An instance's children are the nodes of its fieldValues; its comments, and those in
       its fieldValues, go before the next of them. -->
  <xsl:key name="before-instance-child" match="ProtoInstance/comment() | ProtoInstance/fieldValue/comment()"
      use="generate-id((following-sibling::*[parent::fieldValue] |
                        ../self::fieldValue/following-sibling::fieldValue/* |
                        following-sibling::fieldValue/*)[1])"/>

  <xsl:template match="/">
    <xsl:text>#VRML V2.0 utf8&#10;</xsl:text>
    <xsl:for-each select="X3D/head/meta">
      <xsl:value-of select="concat('# meta ', @name, ': ', @content, '&#10;')"/>
    </xsl:for-each>
    <xsl:apply-templates select="comment() | X3D/comment() | X3D/head/comment()"/>
    <xsl:text>&#10;</xsl:text>
    <xsl:apply-templates select="X3D/Scene/* | X3D/Scene/comment()"/>
  </xsl:template>

  <!-- A comment as one '#' line (its white space runs made single spaces), after a blank line,
       so that two comments in a row stay two: the classic reader joins adjacent '#' lines. -->
  <xsl:template match="comment()">
    <xsl:if test="normalize-space(.) != ''">
      <xsl:value-of select="concat('&#10;# ', normalize-space(.), '&#10;')"/>
    </xsl:if>
  </xsl:template>

  <xsl:template match="ROUTE">
    <xsl:value-of select="concat('ROUTE ', @fromNode, '.', @fromField, ' TO ', @toNode, '.', @toField, '&#10;')"/>
  </xsl:template>

  <xsl:template match="ProtoDeclare">
    <xsl:value-of select="concat('PROTO ', @name, ' [&#10;')"/>
    <xsl:apply-templates select="comment() | ProtoInterface/comment() | ProtoInterface/field/comment()"/>
    <xsl:for-each select="ProtoInterface/field">
      <xsl:call-template name="declaration"/>
    </xsl:for-each>
    <xsl:text>] {&#10;</xsl:text>
    <xsl:apply-templates select="ProtoBody/* | ProtoBody/comment()"/>
    <xsl:text>}&#10;</xsl:text>
  </xsl:template>

  <!-- A field declaration (interface or ComposedShader): access, type, name, value or IS. -->
  <xsl:template name="declaration">
    <xsl:value-of select="concat(substring-before(substring-after($access, concat('|', @accessType, ':')), '|'), ' ', @type, ' ', @name)"/>
    <xsl:variable name="is" select="../IS/connect[@nodeField = current()/@name]"/>
    <xsl:choose>
      <xsl:when test="$is"><xsl:value-of select="concat(' IS ', $is/@protoField)"/></xsl:when>
      <xsl:when test="@accessType = 'inputOnly' or @accessType = 'outputOnly'"/>
      <xsl:otherwise>
        <xsl:text> </xsl:text>
        <xsl:call-template name="typed-value">
          <xsl:with-param name="type" select="@type"/>
          <xsl:with-param name="v" select="@value"/>
        </xsl:call-template>
      </xsl:otherwise>
    </xsl:choose>
    <xsl:text>&#10;</xsl:text>
  </xsl:template>

  <xsl:template match="ProtoInstance">
    <xsl:if test="@DEF"><xsl:value-of select="concat('DEF ', @DEF, ' ')"/></xsl:if>
    <xsl:value-of select="concat(@name, ' {&#10;')"/>
    <!-- As for a built-in node, with the nodes of the fieldValues as the children: a comment
         goes before the next of them, wherever it is (the C++ reader's rule). -->
    <xsl:variable name="placed" select="comment() | fieldValue/comment()"/>
    <xsl:apply-templates select="IS/comment() | $placed[not(preceding-sibling::*[parent::fieldValue] |
        ../self::fieldValue/preceding-sibling::fieldValue/* | preceding-sibling::fieldValue/*)]"/>
    <xsl:for-each select="fieldValue">
      <xsl:for-each select="*[1]">
        <xsl:call-template name="instance-comments-before"/>
      </xsl:for-each>
      <xsl:value-of select="concat(@name, ' ')"/>
      <xsl:choose>
        <xsl:when test="*">
          <xsl:variable name="type" select="key('interface', concat(../@name, '|', @name))/@type"/>
          <xsl:if test="$type = 'MFNode'">[&#10;</xsl:if>
          <xsl:for-each select="*">
            <xsl:if test="position() > 1">
              <xsl:call-template name="instance-comments-before"/>
            </xsl:if>
            <xsl:apply-templates select="."/>
          </xsl:for-each>
          <xsl:if test="$type = 'MFNode'">]&#10;</xsl:if>
        </xsl:when>
        <xsl:otherwise>
          <xsl:call-template name="typed-value">
            <xsl:with-param name="type" select="key('interface', concat(../@name, '|', @name))/@type"/>
            <xsl:with-param name="v" select="@value"/>
          </xsl:call-template>
          <xsl:text>&#10;</xsl:text>
        </xsl:otherwise>
      </xsl:choose>
    </xsl:for-each>
    <xsl:apply-templates select="$placed[(preceding-sibling::*[parent::fieldValue] |
        ../self::fieldValue/preceding-sibling::fieldValue/* | preceding-sibling::fieldValue/*) and
        not(following-sibling::*[parent::fieldValue] |
            ../self::fieldValue/following-sibling::fieldValue/* | following-sibling::fieldValue/*)]"/>
    <xsl:text>}&#10;</xsl:text>
  </xsl:template>

  <!-- An instance's comments between its node before the current one and it. -->
  <xsl:template name="instance-comments-before">
    <xsl:apply-templates select="key('before-instance-child', generate-id())[preceding-sibling::*[parent::fieldValue] |
        ../self::fieldValue/preceding-sibling::fieldValue/* | preceding-sibling::fieldValue/*]"/>
  </xsl:template>

  <!-- A built-in (or unknown) node. -->
  <xsl:template match="*">
    <xsl:choose>
      <xsl:when test="@USE"><xsl:value-of select="concat('USE ', @USE, '&#10;')"/></xsl:when>
      <xsl:otherwise>
        <xsl:if test="@DEF"><xsl:value-of select="concat('DEF ', @DEF, ' ')"/></xsl:if>
        <xsl:value-of select="concat(local-name(), ' {&#10;')"/>
        <!-- Comments go where the C++ writers put them: before the child node they precede;
             at the start those inside field and IS and those before the first child; at the
             end those after the last. -->
        <xsl:apply-templates select="comment()[not(preceding-sibling::*[not(self::field or self::IS)])] |
            field/comment() | IS/comment() | fieldValue/comment()"/>
        <xsl:for-each select="field">
          <xsl:call-template name="declaration"/>
        </xsl:for-each>
        <xsl:for-each select="IS/connect[not(@nodeField = ../../field/@name)]">
          <xsl:value-of select="concat(@nodeField, ' IS ', @protoField, '&#10;')"/>
        </xsl:for-each>
        <!-- X3D 4.0's class, id and style (for HTML) are not VRML97 fields; FontStyle's style is. -->
        <xsl:for-each select="@*[local-name() != 'DEF' and local-name() != 'containerField' and
            local-name() != 'class' and local-name() != 'id' and
            not(local-name() = 'style' and local-name(..) != 'FontStyle' and
                local-name(..) != 'ScreenFontStyle')]">
          <xsl:value-of select="concat(local-name(), ' ')"/>
          <xsl:call-template name="untyped-value">
            <xsl:with-param name="name" select="local-name()"/>
            <xsl:with-param name="node" select="local-name(..)"/>
            <xsl:with-param name="v" select="."/>
          </xsl:call-template>
          <xsl:text>&#10;</xsl:text>
        </xsl:for-each>
        <xsl:if test="self::ShaderPart or self::Script or self::ShaderProgram">
          <xsl:if test="normalize-space(text()) != ''">
            <xsl:text>sourceCode "</xsl:text>
            <xsl:call-template name="escape">
              <xsl:with-param name="s"><xsl:call-template name="without-indentation"><xsl:with-param name="s" select="string(.)"/></xsl:call-template></xsl:with-param>
            </xsl:call-template>
            <xsl:text>"&#10;</xsl:text>
          </xsl:if>
        </xsl:if>
        <!-- Child nodes, grouped by the field they go into, in order of first appearance. -->
        <xsl:variable name="kids" select="*[not(self::field or self::IS)]"/>
        <xsl:for-each select="$kids">
          <xsl:variable name="cf"><xsl:call-template name="container"/></xsl:variable>
          <xsl:variable name="earlier">
            <xsl:for-each select="preceding-sibling::*[not(self::field or self::IS)]">
              <xsl:variable name="c"><xsl:call-template name="container"/></xsl:variable>
              <xsl:if test="$c = $cf">x</xsl:if>
            </xsl:for-each>
          </xsl:variable>
          <xsl:if test="$earlier = ''">
            <xsl:variable name="many" select="contains($mf, concat('|', $cf, '|'))"/>
            <xsl:call-template name="comments-before-child"/>
            <xsl:value-of select="concat($cf, ' ')"/>
            <xsl:if test="$many">[&#10;</xsl:if>
            <xsl:variable name="first" select="generate-id()"/>
            <xsl:for-each select=". | following-sibling::*[not(self::field or self::IS)]">
              <xsl:variable name="c"><xsl:call-template name="container"/></xsl:variable>
              <xsl:if test="$c = $cf">
                <xsl:if test="generate-id() != $first"><xsl:call-template name="comments-before-child"/></xsl:if>
                <xsl:apply-templates select="."/>
              </xsl:if>
            </xsl:for-each>
            <xsl:if test="$many">]&#10;</xsl:if>
          </xsl:if>
        </xsl:for-each>
        <xsl:apply-templates select="comment()[preceding-sibling::*[not(self::field or self::IS)] and
            not(following-sibling::*[not(self::field or self::IS)])]"/>
        <xsl:text>}&#10;</xsl:text>
      </xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <!-- The comments between the child node before the current one and it. -->
  <xsl:template name="comments-before-child">
    <xsl:apply-templates select="key('before-child', generate-id())[preceding-sibling::*[not(self::field or self::IS)]]"/>
  </xsl:template>

  <!-- A writer's indentation after the source (CDATA, then a line break and spaces before
       the end tag) is not part of it; XPath sees CDATA and text as one string. -->
  <xsl:template name="without-indentation">
    <xsl:param name="s"/>
    <xsl:param name="stripped" select="false()"/>
    <xsl:variable name="last" select="substring($s, string-length($s))"/>
    <xsl:choose>
      <xsl:when test="$last = ' ' or $last = '&#9;'">
        <xsl:call-template name="without-indentation">
          <xsl:with-param name="s" select="substring($s, 1, string-length($s) - 1)"/>
          <xsl:with-param name="stripped" select="true()"/>
        </xsl:call-template>
      </xsl:when>
      <xsl:when test="$stripped and $last = '&#10;' and substring($s, string-length($s) - 1, 1) = '&#10;'">
        <xsl:value-of select="substring($s, 1, string-length($s) - 1)"/>
      </xsl:when>
      <xsl:otherwise><xsl:value-of select="$s"/></xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <xsl:template name="container">
    <xsl:choose>
      <xsl:when test="@containerField"><xsl:value-of select="@containerField"/></xsl:when>
      <xsl:when test="contains($containers, concat('|', local-name(), ':'))">
        <xsl:value-of select="substring-before(substring-after($containers, concat('|', local-name(), ':')), '|')"/>
      </xsl:when>
      <xsl:otherwise>children</xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <xsl:template name="typed-value">
    <xsl:param name="type"/>
    <xsl:param name="v"/>
    <xsl:choose>
      <xsl:when test="$type = 'SFString'">
        <xsl:text>"</xsl:text>
        <xsl:call-template name="escape"><xsl:with-param name="s" select="$v"/></xsl:call-template>
        <xsl:text>"</xsl:text>
      </xsl:when>
      <xsl:when test="$type = 'SFBool' or $type = 'MFBool'">
        <xsl:if test="starts-with($type, 'MF')">[ </xsl:if>
        <xsl:value-of select="translate($v, 'truefals', 'TRUEFALS')"/>
        <xsl:if test="starts-with($type, 'MF')"> ]</xsl:if>
      </xsl:when>
      <xsl:when test="$type = 'SFNode'">NULL</xsl:when>
      <xsl:when test="starts-with($type, 'MF')"><xsl:value-of select="concat('[ ', $v, ' ]')"/></xsl:when>
      <xsl:otherwise><xsl:value-of select="$v"/></xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <xsl:template name="untyped-value">
    <xsl:param name="name"/>
    <xsl:param name="node"/>
    <xsl:param name="v"/>
    <!-- type is an MFString only in NavigationInfo (ShaderPart's is an SFString). -->
    <xsl:variable name="many" select="contains($mf, concat('|', $name, '|')) and not($name = 'type' and $node != 'NavigationInfo')"/>
    <xsl:choose>
      <xsl:when test="$v = 'true' or $v = 'false'">
        <xsl:value-of select="translate($v, 'truefals', 'TRUEFALS')"/>
      </xsl:when>
      <xsl:when test="$many"><xsl:value-of select="concat('[ ', $v, ' ]')"/></xsl:when>
      <xsl:when test="translate($v, '0123456789.-+eE ,&#9;&#10;&#13;', '') = '' and normalize-space($v) != ''">
        <xsl:value-of select="$v"/>
      </xsl:when>
      <xsl:otherwise>
        <xsl:text>"</xsl:text>
        <xsl:call-template name="escape"><xsl:with-param name="s" select="$v"/></xsl:call-template>
        <xsl:text>"</xsl:text>
      </xsl:otherwise>
    </xsl:choose>
  </xsl:template>

  <!-- " and \ escaped: one step per occurrence, not per character (shader sources are long). -->
  <xsl:template name="escape">
    <xsl:param name="s"/>
    <xsl:variable name="q" select="substring-before($s, '&quot;')"/>
    <xsl:variable name="b" select="substring-before($s, '\')"/>
    <xsl:choose>
      <xsl:when test="contains($s, '&quot;') and (not(contains($s, '\')) or string-length($q) &lt; string-length($b))">
        <xsl:value-of select="concat($q, '\&quot;')"/>
        <xsl:call-template name="escape"><xsl:with-param name="s" select="substring-after($s, '&quot;')"/></xsl:call-template>
      </xsl:when>
      <xsl:when test="contains($s, '\')">
        <xsl:value-of select="concat($b, '\\')"/>
        <xsl:call-template name="escape"><xsl:with-param name="s" select="substring-after($s, '\')"/></xsl:call-template>
      </xsl:when>
      <xsl:otherwise><xsl:value-of select="$s"/></xsl:otherwise>
    </xsl:choose>
  </xsl:template>
</xsl:stylesheet>
