// Scene documents: every value knows its line; syntax errors name file and line.
#include "glint/contract/document.h"

#include <gtest/gtest.h>

namespace glint {
namespace {

std::string parse_error(const std::string& text) {
  try {
    Document::parse_string(text, "bad.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(Document, RecordsTheLineOfEveryValue) {
  const auto doc = Document::parse_string("{\n  \"a\": 1,\n  \"b\": [\n    2,\n    {\"c\": true}\n  ]\n}\n", "s.json");
  const Json& root = doc->root();
  EXPECT_EQ(doc->location(root["a"]).line, 2);
  EXPECT_EQ(doc->location(root["b"]).line, 3);
  EXPECT_EQ(doc->location(root["b"][0]).line, 4);
  EXPECT_EQ(doc->location(root["b"][1]).line, 5);
  EXPECT_EQ(doc->location(root["b"][1]["c"]).line, 5);
  EXPECT_EQ(doc->location(root["a"]).str(), "s.json:2");
}

TEST(Document, NumberAtEndOfLineKeepsItsLine) {
  // The lexer reads one character past a number; that must not move it to the next line.
  const auto doc = Document::parse_string("{\"x\": [1,\n2\n], \"y\": 3\n}", "s.json");
  EXPECT_EQ(doc->location(doc->root()["x"][0]).line, 1);
  EXPECT_EQ(doc->location(doc->root()["x"][1]).line, 2);
  EXPECT_EQ(doc->location(doc->root()["y"]).line, 3);
}

TEST(Document, CommentsAreSkippedAndLinesStillCount) {
  const auto doc = Document::parse_string(
      "// a scene\n{\n  /* the\n  film */ \"a\": 1, // one\n  \"b\": /* two */ 2\n}\n", "s.json");
  EXPECT_EQ(doc->root()["a"], 1);
  EXPECT_EQ(doc->location(doc->root()["a"]).line, 4);
  EXPECT_EQ(doc->location(doc->root()["b"]).line, 5);
  EXPECT_EQ(parse_error("{\"a\": 1 /* never closed }"),
            "bad.json:1: JSON syntax error: syntax error while parsing object - invalid comment; missing closing "
            "'*/'; last read: '1 /* never closed }'; expected '}'");
}

TEST(Document, SyntaxErrorNamesFileAndLine) {
  EXPECT_EQ(parse_error("{\n  \"a\": 1,\n  \"b\": \n}"),
            "bad.json:4: JSON syntax error: syntax error while parsing value - unexpected '}'; expected '[', '{', or a literal");
  EXPECT_EQ(parse_error("{\"a\": 1,}"),
            "bad.json:1: JSON syntax error: syntax error while parsing object key - unexpected '}'; expected string literal");
  EXPECT_EQ(parse_error("{\n\"a\": 1\n\"b\": 2}"),
            "bad.json:3: JSON syntax error: syntax error while parsing object - unexpected string literal; expected '}'");
  EXPECT_EQ(parse_error("{\"a\": 1e999}"), "bad.json:1: JSON syntax error: number overflow parsing '1e999'");
}

TEST(Document, RejectsDuplicateKeysAndNonObjects) {
  EXPECT_EQ(parse_error("{\"a\": 1,\n \"a\": 2}"), "bad.json:2: duplicate key \"a\"");
  EXPECT_EQ(parse_error("[1, 2]"), "bad.json:1: a scene file must hold one JSON object");
}

TEST(Document, OverridesFromTheCommandLine) {
  auto doc = Document::parse_string(R"({"film": {"spp": 1}, "shapes": [{"radius": 1}]})", "s.json");
  doc->apply_override("film.spp=64");
  doc->apply_override("shapes.0.radius=2.5");
  doc->apply_override("camera.type=pinhole");
  EXPECT_EQ(doc->root()["film"]["spp"], 64);
  EXPECT_EQ(doc->root()["shapes"][0]["radius"], 2.5);
  EXPECT_EQ(doc->root()["camera"]["type"], "pinhole");
  EXPECT_EQ(doc->location(doc->root()["film"]["spp"]).str(), "--set film.spp=64");
  EXPECT_THROW(doc->apply_override("shapes.7.radius=1"), SceneError);
  EXPECT_THROW(doc->apply_override("novalue"), SceneError);
}

}  // namespace
}  // namespace glint
