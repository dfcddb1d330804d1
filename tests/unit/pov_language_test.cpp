// The POV-Ray scene language as glint runs it: tokens, expressions, directives, macros, scopes
// and include files, checked through the values a scene ends up with (docs/povray_import.md).
#include "glint/frontend/pov_scene.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace glint {
namespace {

namespace fs = std::filesystem;

PovScene run(const std::string& text, const fs::path& dir = fs::temp_directory_path(), bool lenient = false) {
  PovImportOptions o;
  o.lenient = lenient;
  return translate_pov_text(text, "test.pov", dir, o);
}

// The radius of the first sphere: a probe for a float the scene computed.
double probe(const std::string& text) {
  const PovScene s = run(text + "\nsphere { 0, Probe }\n");
  return s.document->root()["shapes"][0]["radius"].get<double>();
}

// The error a scene stops with ("" when it runs).
std::string error_of(const std::string& text) {
  try {
    run(text);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(PovLexer, NestedCommentsStringsAndNumbers) {
  EXPECT_DOUBLE_EQ(probe("/* outer /* inner */ still comment */ #declare Probe = .5e1; // tail"), 5.0);
  EXPECT_DOUBLE_EQ(probe("#declare S = \"a\\\"b\\\\\"; #declare Probe = strlen(S);"), 4.0);  // a"b\ .
  EXPECT_DOUBLE_EQ(probe("#   declare Probe = 3.;"), 3.0);
  EXPECT_EQ(error_of("sphere { 0, 1 }\n/* never\nclosed"), "test.pov:2: this /* comment is never closed");
  EXPECT_EQ(error_of("#declare S = \"open;\n"), "test.pov:1: this string is never closed (a '\"' is missing)");
}

TEST(PovExpressions, PrecedenceAndOperators) {
  EXPECT_DOUBLE_EQ(probe("#declare Probe = 1 + 2 * 3 - 4 / 2;"), 5.0);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = -2 * -3;"), 6.0);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = (1 < 2) & (3 >= 3) & !(1 = 2);"), 1.0);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = 0 ? 5 : 1 | 0 ? 7 : 8;"), 7.0);
  // Inside <...> a '>' closes the vector; a comparison needs parentheses.
  EXPECT_DOUBLE_EQ(probe("#declare V = <1, (2 > 1), 3>; #declare Probe = V.y + V.z;"), 4.0);
  EXPECT_DOUBLE_EQ(probe("#declare V = <1, 2, 3> * 2 + 1; #declare Probe = V.x + V.y + V.z;"), 15.0);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = vlength(<3, 4, 0>) + vdot(x, y) + pi - pi;"), 5.0);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = vcross(x, y).z + mod(7, 3) + div(7, 2) + int(-2.5);"), 3.0);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = select(-1, 10, 20) + select(0, 1, 2, 3) + max(1, 4, 2);"), 16.0);
  EXPECT_EQ(error_of("#declare A = 1 / 0;"), "test.pov:1: division by zero");
  EXPECT_EQ(error_of("#declare A = \"s\" + 1;"), "test.pov:1: cannot apply '+' to a string and a float");
}

TEST(PovExpressions, ColoursPromoteAsTheDocumentationSays) {
  // `color 0.4` sets all five components, filter and transmit too; `rgb 0.4` only red, green, blue.
  EXPECT_DOUBLE_EQ(probe("#declare C = color 0.4; #declare Probe = C.filter + C.transmit;"), 0.8);
  EXPECT_DOUBLE_EQ(probe("#declare C = rgb 0.4; #declare Probe = C.filter + C.transmit + C.green;"), 0.4);
  EXPECT_DOUBLE_EQ(probe("#declare C = rgbft <1, 0, 0, 0.25, 0.5>; #declare Probe = C.red + C.t + C.transmit;"), 1.75);
  EXPECT_DOUBLE_EQ(probe("#declare C = color red 1 green 0.5 filter 0.25; #declare Probe = C.green + C.filter;"), 0.75);
  EXPECT_DOUBLE_EQ(probe("#declare C = rgb <1, 0.5, 0> * 0.5; #declare Probe = C.red + C.green;"), 0.75);
}

TEST(PovExpressions, StringFunctions) {
  EXPECT_DOUBLE_EQ(probe("#declare Probe = strlen(concat(\"ab\", str(1.5, 0, 2), chr(65)));"), 7.0);  // ab1.50A
  EXPECT_DOUBLE_EQ(probe("#declare Probe = val(substr(\"x12.5y\", 2, 4));"), 12.5);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = strcmp(strupr(\"ab\"), \"AB\") + asc(\"a\");"), 97.0);
}

TEST(PovFunctions, CalledWhileParsingTheyComputeTheirBody) {
  EXPECT_DOUBLE_EQ(probe("#declare F = function { x + y * z } #declare Probe = F(1, 2, 3);"), 7.0);
  EXPECT_DOUBLE_EQ(probe("#declare Sq = function(a) { a * a } #declare G = function(a, b) { Sq(a) - b / 2 }"
                         "#declare Probe = G(3, 4);"),
                     7.0);
  // u and v are x and y; POV-Ray's = compares, int() truncates, log() is base 10, ln() natural.
  EXPECT_DOUBLE_EQ(probe("#declare F = function(u, v) { (x = 2) + int(-y) + log(100) + ln(1) }"
                         "#declare Probe = F(2, 1.5);"),
                     1 - 1 + 2 + 0);
  EXPECT_DOUBLE_EQ(probe("#declare K = 4; #declare V = <1, 2, 3>;"
                         "#declare F = function { select(x, K, V.y, V.z) } #declare Probe = F(0, 0, 0) + F(-1, 0, 0);"),
                     2 + 4);
  EXPECT_DOUBLE_EQ(probe("#declare F = function { max(x, y, z, 0.5) + mod(7, 3) + (x > 0 ? 10 : 20) }"
                         "#declare Probe = F(0.25, 0, 0);"),
                     0.5 + 1 + 10);
  EXPECT_DOUBLE_EQ(probe("#declare F = function { x + clock + image_width * 0 } #declare Probe = F(2, 0, 0);"), 2.0);
  EXPECT_EQ(error_of("#declare F = function(a) { a } #declare P = F(1, 2);"),
            "test.pov:1: \"F\" takes 1 arguments, not 2");
  EXPECT_EQ(error_of("#declare F = function { x * Nothing }"),
            "test.pov:1: unknown identifier \"Nothing\" in the function");
  EXPECT_EQ(error_of("#declare F = function { pow(x) }"), "test.pov:1: pow() takes 2 arguments, not 1");
  EXPECT_EQ(error_of("#declare P = function { pigment { rgb 1 } }\n#declare F = function { P(x, y, z) }"),
            "test.pov:2: \"P\" gives a colour: the function takes a channel of it (.x, .red, .gray...)");
  EXPECT_EQ(error_of("#declare F = function(a, a) { a }"), "test.pov:1: the parameter \"a\" is named twice");
}

TEST(PovFunctions, APigmentFunctionBecomesAnExpressionTexture) {
  const PovScene s = run(
      "#declare P = function { pigment { checker rgb 1, rgb 0 } }\n"
      "#declare Sq = function(a) { a * a }\n"
      "sphere { 0, 1 pigment { function { Sq(P(x * 2, y, z).gray) - 1e-3 } scale 2 } }\n");
  const Json& colour = s.document->root()["materials"].begin().value()["color"];
  EXPECT_EQ(colour["type"], "function");
  EXPECT_EQ(colour["expression"],
            "(((0.297 * input(0, 0, (x * 2), y, z) + 0.589 * input(0, 1, (x * 2), y, z) + 0.114 * input(0, 2, (x * 2), y, "
            "z)) * (0.297 * input(0, 0, (x * 2), y, z) + 0.589 * input(0, 1, (x * 2), y, z) + 0.114 * input(0, 2, (x * "
            "2), y, z))) - 0.001)");
  ASSERT_EQ(colour["inputs"].size(), 1u);
  EXPECT_EQ(colour["inputs"][0]["type"], "checker");
}

TEST(PovDirectives, ConditionalsAndSwitch) {
  EXPECT_DOUBLE_EQ(probe("#declare A = 2; #if (A = 1) #declare Probe = 1; #elseif (A = 2) #declare Probe = 2; "
                         "#else #declare Probe = 3; #end"),
                   2.0);
  EXPECT_DOUBLE_EQ(probe("#ifdef (Nothing) #declare Probe = 1; #else #declare Probe = 4; #end"), 4.0);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = 0; #ifndef (Probe) #declare Probe = 9; #end"), 0.0);
  // A matching clause runs into the next one until #break.
  EXPECT_DOUBLE_EQ(probe("#declare Probe = 0; #switch (2) #case (1) #declare Probe = 100; #break "
                         "#range (2, 3) #declare Probe = Probe + 1; #case (9) #declare Probe = Probe + 10; #break "
                         "#else #declare Probe = -1; #end"),
                   11.0);
  EXPECT_DOUBLE_EQ(probe("#switch (5) #case (1) #declare Probe = 1; #break #else #declare Probe = 6; #end"), 6.0);
  // A skipped branch runs nothing, nested blocks included.
  EXPECT_DOUBLE_EQ(probe("#declare Probe = 1; #if (0) #if (1) #declare Probe = 2; #end #while (1) #end #end"), 1.0);
}

TEST(PovDirectives, LoopsRunAndEnd) {
  EXPECT_DOUBLE_EQ(probe("#declare Probe = 0; #declare I = 0; #while (I < 10) #declare Probe = Probe + I; "
                         "#declare I = I + 1; #end"),
                   45.0);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = 0; #for (K, 1, 9, 2) #declare Probe = Probe + K; #end"), 25.0);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = 0; #for (K, 3, 1, -1) #declare Probe = Probe * 10 + K; #end"), 321.0);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = 0; #for (K, 1, 100) #if (K > 3) #break #end #declare Probe = K; #end"), 3.0);
  const std::string e = error_of("#declare I = 0;\n#while (I < 1)\n#end\n");
  EXPECT_NE(e.find("steps; a #while that never ends"), std::string::npos) << e;
}

TEST(PovDirectives, MacrosScopesAndRecursion) {
  EXPECT_DOUBLE_EQ(probe("#macro Sq(A) (A * A) #end #declare Probe = Sq(3) + Sq(1 + 1);"), 13.0);
  EXPECT_DOUBLE_EQ(probe("#macro F(N) #if (N <= 1) 1 #else N * F(N - 1) #end #end #declare Probe = F(5);"), 120.0);
  // #local makes a new identifier at the macro's level; #declare of an existing one changes the
  // most local (the documentation's rules).
  EXPECT_DOUBLE_EQ(probe("#declare D = 1; #macro M() #local D = 10; #declare D = D + 1; #end M() "
                         "#declare Probe = D;"),
                   1.0);
  EXPECT_DOUBLE_EQ(probe("#declare D = 1; #macro M() #declare D = D + 1; #end M() M() #declare Probe = D;"), 3.0);
  EXPECT_DOUBLE_EQ(probe("#declare Probe = 2; #undef Probe #ifdef (Probe) #declare Probe = 0; #else "
                         "#declare Probe = 7; #end"),
                   7.0);
  // An identifier passed to a macro is passed by reference.
  EXPECT_DOUBLE_EQ(probe("#declare T = 1; #macro Inc(V) #declare V = V + 1; #end Inc(T) Inc(T) #declare Probe = T;"),
                   3.0);
  const std::string e = error_of("#macro R(N)\n R(N + 1)\n#end\n#declare X = R(1);\n");
  EXPECT_NE(e.find("calls itself more than 200 deep"), std::string::npos) << e;
  EXPECT_EQ(error_of("#macro Two(A, B) A #end\n#declare X = Two(1);"), "test.pov:2: macro \"Two\" takes 2 parameters, not 1");
}

TEST(PovDirectives, Arrays) {
  EXPECT_DOUBLE_EQ(probe("#declare A = array[2][3] { {1, 2, 3}, {4, 5, 6} }; #declare Probe = A[1][2] + "
                         "dimension_size(A, 2);"),
                   9.0);
  EXPECT_DOUBLE_EQ(probe("#declare A = array[3]; #declare A[1] = 8; #ifdef (A[0]) #declare Probe = 0; #else "
                         "#declare Probe = A[1]; #end"),
                   8.0);
  EXPECT_EQ(error_of("#declare A = array[3] { 1, 2, 3 };\nsphere { 0, A[3] }"),
            "test.pov:2: index 3 is outside \"A\" (size 3)");
  // A local array returned as a macro's last word outlives the macro's scope.
  EXPECT_DOUBLE_EQ(probe("#macro M(N) #local A = array[N][2] #local A[1][0] = 7; A #end #declare V = M(3) "
                         "#declare Probe = dimension_size(V, 1) + V[1][0];"),
                   10.0);
}

TEST(PovDirectives, IncludesRunInOrderAndDeclarationsWaitForUse) {
  const fs::path dir = fs::temp_directory_path() / "glint_pov_include_test";
  fs::create_directories(dir);
  std::ofstream(dir / "first.inc") << "#declare Base = 2;\n";
  std::ofstream(dir / "second.inc") << "#declare Twice = Base * 2;\n"
                                        "#declare Blobby = julia_fractal { <-0.083, 0, -0.83, -0.025> }\n";
  // The second include needs the first: the directive after an include's name is the next one,
  // not part of it.
  const PovScene s = run("#include \"first.inc\"\n#include \"second.inc\"\nsphere { 0, Twice }\n", dir);
  EXPECT_DOUBLE_EQ(s.document->root()["shapes"][0]["radius"].get<double>(), 4.0);
  EXPECT_EQ(s.inputs.size(), 3u);
  // Declared from a feature glint lacks: fine until used, then an error naming both places.
  const PovScene unused = run("#declare Base = 1;\n#include \"second.inc\"\n", dir);
  EXPECT_TRUE(unused.document->root()["shapes"].empty());
  try {
    run("#declare Base = 1;\n#include \"second.inc\"\nobject { Blobby }\n", dir);
    FAIL() << "a julia_fractal was used";
  } catch (const SceneError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("test.pov:3: ", 0), 0u) << what;
    EXPECT_NE(what.find("julia_fractal is not supported yet"), std::string::npos) << what;
    EXPECT_NE(what.find("second.inc:2"), std::string::npos) << what;
  }
  fs::remove_all(dir);
}

// #fopen/#write/#read/#fclose (POV-Ray's documentation, "File I/O Directives"): what a scene
// writes stays in memory and reads back, literal by literal; past the end the handle is undefined.
TEST(PovDirectives, FileInputAndOutputStayInMemory) {
  const fs::path dir = fs::temp_directory_path() / "glint_pov_fileio_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_DOUBLE_EQ(probe("#fopen F \"data.txt\" write\n"
                         "#write (F, \"\\\"a\\\",\", 2.5, \",\", <1, 2, 3>, \",\", -1e-3, \"\\n\")\n"
                         "#fclose F\n"
                         "#fopen F \"data.txt\" read\n"
                         "#read (F, S, X, V, Y)\n"
                         "#declare Probe = X + V.y + Y + strlen(S);"),
                   2.5 + 2 - 1e-3 + 1);
  EXPECT_FALSE(fs::exists(dir / "data.txt"));  // nothing reached the disk
  EXPECT_FALSE(fs::exists(fs::temp_directory_path() / "data.txt"));
  // Reading to the end: #while (defined(F)) is how scenes loop over a file.
  std::ofstream(dir / "list.txt") << "1, 2,\n3 ,4\n";
  const PovScene looped = run("#declare Sum = 0; #fopen F \"list.txt\" read\n"
                              "#while (defined(F)) #read (F, A) #ifdef (F) #declare Sum = Sum + A; #end #end\n"
                              "sphere { 0, Sum }\n", dir);
  EXPECT_DOUBLE_EQ(looped.document->root()["shapes"][0]["radius"].get<double>(), 10.0);
  // A written file can be included, as POV-Ray scenes that write their own include files do.
  const PovScene included = run("#fopen G \"made.inc\" write #write (G, \"sphere { 0, 7 }\") #fclose G\n"
                                "#include \"made.inc\"\n", dir);
  EXPECT_DOUBLE_EQ(included.document->root()["shapes"][0]["radius"].get<double>(), 7.0);
  // Errors name what is wrong.
  std::ofstream(dir / "bad.txt") << "1, oops\n";
  try {
    run("#fopen F \"bad.txt\" read #read (F, A, B)\n", dir);
    FAIL() << "bad data was read";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("which is not a string, float or vector literal"), std::string::npos) << e.what();
  }
  EXPECT_NE(error_of("#fopen F \"nowhere.txt\" read\n").find("cannot find \"nowhere.txt\""), std::string::npos);
  EXPECT_NE(error_of("#write (Nope, 1)\n").find("needs a file opened by #fopen"), std::string::npos);
  EXPECT_NE(error_of("#fopen F \"x.txt\" write #write (F, uint8 1)\n").find("binary #write"), std::string::npos);
  fs::remove_all(dir);
}

TEST(PovDirectives, UntranslatableDeclarationsAreSkippedWhole) {
  // Each form ends where POV-Ray's does: a function's body, a call, layered textures, an expression.
  EXPECT_DOUBLE_EQ(probe("#declare F = function (x) { sin(radians(x)) }\n#declare G = function { x * y }\n"
                         "#declare T = texture { pigment { wood } } texture { pigment { rgb 1 } }\n"
                         "#declare V = vturbulence(2, 0.5, 6, x) + 1;\n#declare Probe = 2;"),
                   2.0);
  // trace() fills in its normal argument: skipping it would change what the scene does.
  EXPECT_NE(error_of("#declare N = <0, 0, 0>;\n#declare P = trace(S, 0, y, N);").find("trace() is not supported yet"),
            std::string::npos);
}

TEST(PovDirectives, MessagesAndErrors) {
  const PovScene s = run("#warning \"careful\"\n#debug concat(\"value \", str(2, 0, 0), \"\\n\")\n");
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_EQ(s.warnings[0], "test.pov:1: warning: careful");
  EXPECT_EQ(s.warnings[1], "test.pov:2: value 2");
  EXPECT_EQ(error_of("#if (1)\n#error \"stop here\"\n#end"), "test.pov:2: #error: stop here");
  EXPECT_EQ(error_of("sphere { 0, 1 }\n#if (1)\nsphere { 0, 2 }\n"), "test.pov:2: this block has no #end");
  EXPECT_EQ(error_of("#end"), "test.pov:1: #end without #if, #while, #for, #switch or #macro");
  EXPECT_EQ(error_of("sphere { 0, Radius }"), "test.pov:1: unknown identifier \"Radius\"");
}

}  // namespace
}  // namespace glint
