// Hostile input (issue 15): nesting past slc::kMaxNesting, inputs past slc::kMaxInputBytes and
// malformed SLC-XML are refused with line:column and words, by the API and by the CLI (exit
// 1), never by a crash; shaders just inside the limits convert to every target.
// GCC 12 reports a false -Wrestrict inside std::string concatenation (GCC bug 105329).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wrestrict"
#endif

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "slc/limits.h"
#include "slc_test_util.h"

namespace {

using sx3d::slc::Language;
using sx3d::slc::Stage;

std::string repeat(const std::string& s, int n) {
  std::string out;
  out.reserve(s.size() * static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) out += s;
  return out;
}

const std::string kExpressionTooDeep =
    "expression nested deeper than 256 levels (parentheses, operators, calls)";
const std::string kStatementsTooDeep =
    "statements nested deeper than 256 levels (blocks and control statements)";

// The first error as "line:column: message".
std::string error_of(const std::string& src, Language from, Language to = Language::kGlslEs300) {
  auto r = sx3d::slc::convert(src, from, to, Stage::kFragment, {});
  EXPECT_FALSE(r.ok) << src.substr(0, 200);
  return r.first_error();
}

struct CliRun {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Where run_slc writes file `name` (a folder of this process's own).
std::string cli_file(const std::string& name) {
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("sx3d_slc_limits_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// Runs `shaderx3d slc ARGS FILE` on text written to cli_file(name).
CliRun run_slc(const std::string& arguments, const std::string& name, const std::string& text) {
  std::filesystem::path file = cli_file(name);
  std::ofstream(file, std::ios::binary) << text;
  std::string command = std::string(SHADERX3D_CLI) + " slc " + arguments + " '" + file.string() +
                        "' -o /dev/null 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) output.append(buf.data(), n);
  int status = pclose(pipe);
  std::error_code ec;
  std::filesystem::remove(file, ec);
  std::filesystem::remove(file.parent_path(), ec);  // when empty
  // A crash is not an exit: -signal, so that the asserts below say which.
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status), output};
}

std::string in_main(const std::string& expression) {
  return "void main() { float x = " + expression + "; gl_FragColor = vec4(x); }\n";
}

TEST(Limits, TheIssuesCrashesAreErrorsFromTheCli) {
  // 2,437 parentheses in GLSL, 3,000 in Cg and HLSL, blocks, 20,000 unary minuses: each
  // crashed `shaderx3d slc` with SIGSEGV. The statement is the first level, so the 256th
  // parenthesis is one too many ("void main() { float x = " is 24 columns).
  std::string deep = in_main(repeat("(", 2437) + "1.0" + repeat(")", 2437));
  CliRun glsl = run_slc("--from glsl --stage fragment", "parens.glsl", deep);
  EXPECT_EQ(glsl.exit_code, 1);
  EXPECT_EQ(glsl.output, cli_file("parens.glsl") + ":1:280: error: " + kExpressionTooDeep + "\n");
  std::string cg = "float4 main() : COLOR { return float4" + repeat("(", 3000) + "1.0" +
                   repeat(")", 3000) + "; }\n";
  for (const char* from : {"cg", "hlsl"}) {
    CliRun r = run_slc(std::string("--from ") + from + " --stage fragment", "parens.cg", cg);
    EXPECT_EQ(r.exit_code, 1) << from;
    // "float4 main() : COLOR { return float4(" is 38 columns: float4's '(' is a call's.
    EXPECT_EQ(r.output, cli_file("parens.cg") + ":1:293: error: " + kExpressionTooDeep + "\n")
        << from;
  }
  CliRun blocks = run_slc("--from glsl --stage fragment", "blocks.glsl",
                          "void main() {" + repeat("{", 5000) + repeat("}", 5000) + "}\n");
  EXPECT_EQ(blocks.exit_code, 1);
  EXPECT_EQ(blocks.output, cli_file("blocks.glsl") + ":1:270: error: " + kStatementsTooDeep + "\n");
  // "--" is one token (pre-decrement): 20,000 minuses are 10,000 of them.
  CliRun minus =
      run_slc("--from glsl --stage fragment", "minus.glsl", in_main(repeat("-", 20000) + "x"));
  EXPECT_EQ(minus.exit_code, 1);
  EXPECT_EQ(minus.output, cli_file("minus.glsl") + ":1:535: error: " + kExpressionTooDeep + "\n");
  CliRun spaced =
      run_slc("--from glsl --stage fragment", "minus2.glsl", in_main(repeat("- ", 20000) + "1.0"));
  EXPECT_EQ(spaced.exit_code, 1);
  EXPECT_EQ(spaced.output, cli_file("minus2.glsl") + ":1:535: error: " + kExpressionTooDeep + "\n");
}

TEST(Limits, EveryKindOfNestingIsBounded) {
  auto glsl = [](const std::string& src) { return error_of(src, Language::kGlsl); };
  auto cg = [](const std::string& src) { return error_of(src, Language::kCg); };
  // An operator chain is parsed in a loop but is a tree as deep as it is long.
  EXPECT_EQ(glsl(in_main("1.0" + repeat(" + 1.0", 20000))), "1:1553: " + kExpressionTooDeep);
  EXPECT_EQ(glsl(in_main("1.0" + repeat(" * 1.0 - 1.0", 20000))).substr(0, 2), "1:");
  EXPECT_NE(glsl(in_main("v" + repeat(".x", 20000))).find(kExpressionTooDeep), std::string::npos);
  EXPECT_NE(glsl(in_main("v" + repeat("[0]", 20000))).find(kExpressionTooDeep), std::string::npos);
  EXPECT_NE(
      glsl("void main() { float x; " + repeat("x = ", 20000) + "1.0; }").find(kExpressionTooDeep),
      std::string::npos);
  EXPECT_NE(glsl(in_main(repeat("true ? 1.0 : ", 20000) + "1.0")).find(kExpressionTooDeep),
            std::string::npos);
  EXPECT_NE(
      glsl(in_main(repeat("abs(", 20000) + "1.0" + repeat(")", 20000))).find(kExpressionTooDeep),
      std::string::npos);
  EXPECT_NE(
      glsl(in_main(repeat("float(", 20000) + "1" + repeat(")", 20000))).find(kExpressionTooDeep),
      std::string::npos);
  EXPECT_NE(glsl(in_main("v" + repeat("++", 20000))).find(kExpressionTooDeep), std::string::npos);
  EXPECT_NE(glsl("void main() { " + repeat("if (true) ", 20000) + "; }").find(kStatementsTooDeep),
            std::string::npos);
  EXPECT_NE(glsl("void main() { " + repeat("for (;;) ", 20000) + "; }").find(kStatementsTooDeep),
            std::string::npos);
  EXPECT_NE(
      glsl("void main() { " + repeat("do ", 20000) + ";" + repeat(" while (true);", 20000) + " }")
          .find(kStatementsTooDeep),
      std::string::npos);
  EXPECT_NE(glsl("void main() { " + repeat("while (true) {", 20000) + repeat("}", 20000) + " }")
                .find(kStatementsTooDeep),
            std::string::npos);
  // Cg/HLSL: casts, brace initialisers, nested struct definitions.
  EXPECT_NE(cg("float4 main() : COLOR { return " + repeat("(float4)", 20000) + "1; }")
                .find(kExpressionTooDeep),
            std::string::npos);
  EXPECT_NE(cg("float a[1] = " + repeat("{", 20000) + "1" + repeat("}", 20000) +
               ";\nfloat4 main() : COLOR { return a[0]; }")
                .find(kExpressionTooDeep),
            std::string::npos);
  EXPECT_NE(cg(repeat("struct S { ", 20000) + "float x;" + repeat(" } s;", 20000) +
               "\nfloat4 main() : COLOR { return 1; }")
                .find(kExpressionTooDeep),
            std::string::npos);
  // A statement's depth and its expression's height add up.
  EXPECT_EQ(glsl("void main() { float x = 1.0; " + repeat("{", 200) + "x = " + repeat("(", 60) +
                 "x" + repeat(")", 60) + ";" + repeat("}", 200) + " }")
                .substr(0, 2),
            "1:");
}

TEST(Limits, TypesAndArraysAreBounded) {
  auto cg = [](const std::string& src) { return error_of(src, Language::kCg); };
  // Struct types nested in struct types: the passes that follow types recurse.
  std::string chain = "struct S0 { float x; };\n";
  for (int k = 1; k < 20000; ++k)
    chain += "struct S" + std::to_string(k) + " { S" + std::to_string(k - 1) + " a; };\n";
  EXPECT_EQ(cg(chain + "float4 main() : COLOR { S19999 v = {1}; return 1; }\n"),
            "257:1: struct types nested deeper than 256 levels (members of struct types)");
  // Array sizes (an entry parameter of 2e9 elements was flattened into as many varyings).
  EXPECT_EQ(cg("float4 main(float4 a[2000000000] : TEXCOORD0) : COLOR { return a[0]; }"),
            "1:22: array size 2000000000: 1 to 65536 elements");
  EXPECT_EQ(cg("float a[0 - 4];\nfloat4 main() : COLOR { return 1; }"),
            "1:9: array size -4: 1 to 65536 elements");
  EXPECT_EQ(cg("float a[2147483647 * 2];\nfloat4 main() : COLOR { return 1; }"),
            "1:20: array size 4294967294 is out of range");
  EXPECT_EQ(cg("float4 main(float4 a[100] : TEXCOORD0) : COLOR { return a[0]; }"),
            "1:20: an input array of 100 elements: at most 64, one by one (parameter 'a')");
  EXPECT_EQ(cg("void main(out float4 a[100] : TEXCOORD0, out float4 p : POSITION) { p = 0; }"),
            "1:22: an output array of 100 elements: at most 64, one by one (parameter 'a')");
  EXPECT_EQ(error_of("uniform sampler2D s[100];\nuniform int i;\n"
                     "void main() { gl_FragColor = texture2D(s[i], vec2(0.0)); }\n",
                     Language::kGlsl),
            "3:30: a sampler array indexed by a variable of 100 elements: at most 64, one by one");
}

TEST(Limits, ThePreprocessorIsBounded) {
  auto glsl = [](const std::string& src) { return error_of(src, Language::kGlsl); };
  EXPECT_EQ(glsl(repeat("#if 1\n", 20000) + repeat("#endif\n", 20000) + "void main() {}\n"),
            "257:2: #if groups nested deeper than 256 levels");
  EXPECT_EQ(glsl("#if " + repeat("(", 20000) + "1" + repeat(")", 20000) + "\n#endif\n"),
            "1:261: #if expression nested deeper than 256 levels");
  EXPECT_EQ(glsl("#if " + repeat("- ", 20000) + "1\n#endif\n"),
            "1:517: #if expression nested deeper than 256 levels");
  EXPECT_NE(glsl("#if " + repeat("1 ? 1 : ", 20000) + "1\n#endif\n")
                .find("#if expression nested deeper than 256 levels"),
            std::string::npos);
  // Macro calls nested in their arguments stop at the expansion depth (64), or, when long,
  // at the tokens copied for the arguments.
  auto nested_calls = [](int n) {
    return "#define F(x) x\nvoid main() { float y = " + repeat("F(", n) + "1.0" + repeat(")", n) +
           "; }\n";
  };
  EXPECT_NE(glsl(nested_calls(100)).find("macro expansion too deep"), std::string::npos);
  EXPECT_NE(glsl(nested_calls(20000)).find("macro expansion too large"), std::string::npos);
  EXPECT_TRUE(sx3d::slc::convert(nested_calls(60), Language::kGlsl, Language::kGlslEs300,
                                 Stage::kFragment, {})
                  .ok);
  // Macros that multiply text stop at a token count.
  std::string bomb = "#define A0 x x x x x x x x x x\n";
  for (int k = 1; k < 8; ++k) {
    std::string prev = "A" + std::to_string(k - 1) + " ";
    bomb += "#define A" + std::to_string(k) + " " + repeat(prev, 10) + "\n";
  }
  EXPECT_NE(glsl(bomb + "A7\n").find("macro expansion too large"), std::string::npos);
  // #if arithmetic wraps as a C preprocessor's: no signed overflow, no SIGFPE.
  auto r = sx3d::slc::convert(
      "#if (-9223372036854775807 - 1) / -1 < 0 && 9223372036854775807 + 1 < 0 && "
      "-(-9223372036854775807 - 1) < 0 && (-9223372036854775807 - 1) % -1 == 0\n"
      "void main() { gl_FragColor = vec4(1.0); }\n#endif\n",
      Language::kGlsl, Language::kGlslEs300, Stage::kFragment, {});
  EXPECT_TRUE(r.ok) << slc_test::errors_of(r);
}

TEST(Limits, ShadersJustInsideTheLimitsConvertToEveryTarget) {
  const std::string fragment_end = "; gl_FragColor = vec4(x); }\n";
  std::vector<std::pair<std::string, Language>> inputs = {
      // 255 levels of parentheses below the statement.
      {in_main(repeat("(", 254) + "1.0" + repeat(")", 254)), Language::kGlsl},
      {in_main(repeat("- ", 254) + "1.0"), Language::kGlsl},
      {"void main() { float y = 1.0; float x = 1.0" + repeat(" + y", 250) + fragment_end,
       Language::kGlsl},
      // int + float: every operand an implicit conversion, a level more in the checked tree.
      {"void main() { int y = 1; float x = 1.0" + repeat(" + float(y) * 2.0", 120) + fragment_end,
       Language::kGlsl},
      {"void main() { float x = 1.0; " + repeat("{", 250) + "x += 1.0;" + repeat("}", 250) +
           " gl_FragColor = vec4(x); }\n",
       Language::kGlsl},
      {"float f(float a) { return a; }\n" + in_main(repeat("f(", 250) + "1.0" + repeat(")", 250)),
       Language::kGlsl},
      {"float4 main(float4 c : COLOR0) : COLOR { int i = 1; float x = 1" + repeat(" + i", 250) +
           "; return float4(x); }\n",
       Language::kCg},
      {"float4 main(float4 c : COLOR0) : COLOR { float x = " + repeat("(", 250) + "c.x" +
           repeat(")", 250) + "; return float4(x); }\n",
       Language::kHlsl},
  };
  for (const auto& [src, from] : inputs) {
    for (Language to : {Language::kGlslEs300, Language::kGlsl120, Language::kCg, Language::kHlsl,
                        Language::kXml}) {
      auto r = sx3d::slc::convert(src, from, to, Stage::kFragment, {});
      EXPECT_TRUE(r.ok) << src.substr(0, 120) << " to " << sx3d::slc::language_name(to) << "\n"
                        << slc_test::errors_of(r);
    }
  }
}

TEST(Limits, DeepXmlIsRefusedInWords) {
  std::string head = "<shader version=\"1\" dialect=\"glsl\" stage=\"fragment\" entry=\"main\">\n";
  // 100,000 elements deep: tinyxml2 stops at its own depth (100), refused with a line.
  std::string deep = head + repeat("<a>", 100000) + repeat("</a>", 100000) + "\n</shader>\n";
  auto r = sx3d::slc::convert(deep, Language::kXml, Language::kGlslEs300, Stage::kFragment, {});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.first_error(),
            "2:1: XML: elements nested deeper than 100 levels (the XML reader's limit)");
  CliRun cli = run_slc("--from xml --to cg", "deep.xml", deep);
  EXPECT_EQ(cli.exit_code, 1);
  EXPECT_EQ(cli.output, cli_file("deep.xml") +
                            ":2:1: error: XML: elements nested deeper "
                            "than 100 levels (the XML reader's limit)\n");
  // Deep but within tinyxml2's limit: SLC-XML of a deep expression reads back.
  std::string src = in_main(repeat("-", 1) + repeat("(- ", 80) + "1.0" + repeat(")", 80));
  auto xml = sx3d::slc::convert(src, Language::kGlsl, Language::kXml, Stage::kFragment, {});
  ASSERT_TRUE(xml.ok) << slc_test::errors_of(xml);
  auto back = sx3d::slc::convert(xml.code, Language::kXml, Language::kGlslEs300, Stage::kFragment);
  EXPECT_TRUE(back.ok) << slc_test::errors_of(back);
}

TEST(Limits, MalformedXmlIsSaidInWordsWithLineAndColumn) {
  auto xml_error = [](const std::string& text) {
    return error_of(text, Language::kXml, Language::kCg);
  };
  EXPECT_EQ(xml_error("<shader dialect=\"cg\" stage=\"vertex\">\n<global>\n"),
            "3:1: malformed XML: the text ends inside <global> (opened at line 2, column 1): the "
            "file is cut short, or an end tag is missing");
  EXPECT_EQ(xml_error("<shader dialect=\"cg\" stage=\"vertex\">\n  <global a=1/>\n</shader>"),
            "2:3: malformed XML: an attribute that is not name=\"value\" (values need quotes; a "
            "name once) in <global>");
  EXPECT_EQ(xml_error("<shader dialect=\"cg\" stage=\"vertex\">\n</global>\n</shader>"),
            "2:1: malformed XML: </global> where </shader> was expected (<shader> opened at line "
            "1, column 1)");
  EXPECT_EQ(xml_error(""), "0:0: malformed XML: no element at all");
  // The reader's own errors have a column too.
  EXPECT_EQ(xml_error("<shader dialect=\"cg\" stage=\"vertex\">\n  <oops/>\n</shader>"),
            "2:3: XML: unexpected <oops> at the top level");
}

TEST(Limits, InputsOverTheSizeLimitAreRefusedBeforeWork) {
  std::string big(sx3d::slc::kMaxInputBytes + 1, ' ');
  auto r = sx3d::slc::convert(big, Language::kGlsl, Language::kGlslEs300, Stage::kFragment, {});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.first_error(),
            "0:0: the input is 1048577 bytes, over the SLC's limit of 1048576 bytes (1 MiB)");
  auto p = sx3d::slc::convert_program(big, "void main() {}", Language::kGlsl, Language::kGlslEs300);
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.vertex.first_error(), r.first_error());
  // The CLI refuses the file before reading it.
  CliRun cli = run_slc("--from cg --stage fragment", "big.cg", big);
  EXPECT_EQ(cli.exit_code, 1);
  EXPECT_EQ(cli.output, "shaderx3d slc: " + cli_file("big.cg") +
                            ": the file is 1048577 bytes, over the "
                            "SLC's input limit of 1048576 bytes (1 MiB)\n");
  // #include'd text counts.
  sx3d::slc::Options o;
  o.include_resolver = [](std::string_view) -> std::optional<std::string> {
    return std::string(sx3d::slc::kMaxInputBytes, ' ');
  };
  auto inc = sx3d::slc::convert("#include \"a.h\"\nvoid main() {}\n", Language::kGlsl,
                                Language::kGlslEs300, Stage::kFragment, o);
  EXPECT_FALSE(inc.ok);
  EXPECT_EQ(inc.first_error(),
            "1:2: #include \"a.h\" makes the input 1048606 bytes, over the SLC's limit of 1048576");
}

}  // namespace
