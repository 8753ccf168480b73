// Keys: canonical values, only what a stage reads, versions.
#include <gtest/gtest.h>

#include "pipeline/plan.h"
#include "pipeline/stage_key.h"
#include "tests/support/fake_stages.h"

namespace ppipe::pipeline {
namespace {

using nlohmann::json;
using testing::fake_recipe;
using testing::FakeStageLog;
using testing::make_fake_registry;

TEST(CanonicalJson, FloatsInShortestRoundTripForm) {
  EXPECT_EQ(canonical_json(json(0.05)), "0.05");
  EXPECT_EQ(canonical_json(json(5e-2)), "0.05");
  EXPECT_EQ(canonical_json(json(1e-6)), "1e-06");
  EXPECT_EQ(canonical_json(json(0.1 + 0.2)), "0.30000000000000004");  // never rounded away
  EXPECT_EQ(canonical_json(json(2.0)), "2.0");
}

TEST(CanonicalJson, ObjectKeysSorted) {
  json a = json::object();
  a["zeta"] = 1;
  a["alpha"] = 2;
  json b = json::object();
  b["alpha"] = 2;
  b["zeta"] = 1;
  EXPECT_EQ(canonical_json(a), canonical_json(b));
  EXPECT_EQ(canonical_json(a), R"({"alpha":2,"zeta":1})");
}

TEST(FlattenJson, LeafPaths) {
  std::vector<std::pair<std::string, json>> leaves;
  flatten_json(json::parse(R"({"c":[{"m":1.5},{"m":2}],"s":{"t":null}})"), "", leaves);
  ASSERT_EQ(leaves.size(), 3u);
  EXPECT_EQ(leaves[0].first, "c[0].m");
  EXPECT_EQ(leaves[1].first, "c[1].m");
  EXPECT_EQ(leaves[2].first, "s.t");
}

TEST(KeyText, LabelledLinesAndDigest) {
  KeyInput input;
  input.stage = "place";
  input.stage_version = 3;
  input.params = {{"placement.phi0", json(0.05)}};
  input.inputs = {{"sample", "0123456789abcdef0123456789abcdef"}};
  input.seed = 42;
  const std::string text = key_text(input);
  EXPECT_EQ(text,
            "ppipe-key 1\nstage place\nversion 3\nparam placement.phi0 0.05\n"
            "input sample 0123456789abcdef0123456789abcdef\nseed 42\n");
  // XXH3-128 of the text's bytes, high half first, as the reference tool
  // prints it: printf '<the text above>' | xxhsum -H2. Guards the digest
  // (algorithm, seed, byte order of the halves) and that the key is taken
  // of the text exactly, with no trimming or re-encoding.
  EXPECT_EQ(key_from_text(text), "c82ba161b62d97a6885d238e624255f9");
  input.seed = 43;
  EXPECT_NE(key_from_text(key_text(input)), key_from_text(text));
}

TEST(KeyDifferences, NamesTheChangedField) {
  const std::string before = "ppipe-key 1\nstage p\nversion 1\nparam x.a 1\ninput s k1\n";
  const std::string after = "ppipe-key 1\nstage p\nversion 2\nparam x.a 2\ninput s k2\n";
  const auto d = key_differences(before, after);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0], "input s changed (its own key differs)");
  EXPECT_EQ(d[1], "x.a: 1 -> 2");
  EXPECT_EQ(d[2], "version: 1 -> 2");
}

// Keys of every stage for one single-scene recipe.
std::map<std::string, std::string> keys_for(const std::string& yaml, int version_of_second = 1) {
  auto log = std::make_shared<FakeStageLog>();
  auto registry = make_fake_registry(log, version_of_second);
  const Recipe recipe = parse_recipe(yaml, "r.yaml", *registry);
  const Plan plan = make_plan(recipe, *registry);
  std::map<std::string, std::string> keys;
  for (const auto& node : plan.nodes) keys[node.stage] = node.key;
  return keys;
}

TEST(StageKeys, SpellingOfANumberDoesNotMatter) {
  EXPECT_EQ(keys_for(fake_recipe("alpha: {a: 0.05}\n")),
            keys_for(fake_recipe("alpha: {a: 5.0e-2}\n")));
  EXPECT_EQ(keys_for(fake_recipe("alpha: {a: 1}\n")), keys_for(fake_recipe()));  // 1 is the default
}

TEST(StageKeys, AParameterAStageDoesNotReadLeavesItsKey) {
  const auto base = keys_for(fake_recipe());
  const auto changed = keys_for(fake_recipe("gamma: {d: 5}\n"));  // read by third only
  EXPECT_EQ(base.at("first"), changed.at("first"));
  EXPECT_EQ(base.at("second"), changed.at("second"));
  EXPECT_EQ(base.at("side"), changed.at("side"));
  EXPECT_NE(base.at("third"), changed.at("third"));
}

TEST(StageKeys, OutputOnlySettingsAreNotInTheKey) {
  EXPECT_EQ(keys_for(fake_recipe()), keys_for(fake_recipe("beta: {verbosity: 3}\n")));
}

TEST(StageKeys, VersionBumpChangesTheStageAndItsDescendantsOnly) {
  const auto base = keys_for(fake_recipe());
  const auto bumped = keys_for(fake_recipe(), /*version_of_second=*/2);
  EXPECT_EQ(base.at("first"), bumped.at("first"));
  EXPECT_EQ(base.at("side"), bumped.at("side"));  // a sibling, not a descendant
  EXPECT_NE(base.at("second"), bumped.at("second"));
  EXPECT_NE(base.at("third"), bumped.at("third"));
}

TEST(StageKeys, UpstreamChangePropagatesDownstream) {
  const auto base = keys_for(fake_recipe());
  const auto changed = keys_for(fake_recipe("alpha: {b: 2}\n"));
  for (const char* stage : {"first", "second", "third", "side"}) {
    EXPECT_NE(base.at(stage), changed.at(stage)) << stage;
  }
}

TEST(StageKeys, CampaignSeedEntersOnlySeededStagesDirectly) {
  const auto a = keys_for(fake_recipe());
  std::string other = fake_recipe();
  other.replace(other.find("seed: 7"), 7, "seed: 8");
  const auto b = keys_for(other);
  EXPECT_NE(a.at("first"), b.at("first"));    // seeded
  EXPECT_NE(a.at("second"), b.at("second"));  // through its input only
}

}  // namespace
}  // namespace ppipe::pipeline
