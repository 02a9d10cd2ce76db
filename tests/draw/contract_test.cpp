// The figure contracts (src/spec/figure_contract.hpp) against everything that relies on them:
// the registry's table lists the same ids; every claim and report table of paper/claims.toml
// and paper/extra/claims/ reads a dataset a contract declares, under a key it declares for that
// sidecar; and the sidecars the compute stages write carry exactly the declared keys (the
// cheap paper figures from their specs, two extras at their CI profile).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>
#include <nlohmann/json.hpp>

#include "figure_test_data.hpp"
#include "report/claims.hpp"
#include "spec/figure_contract.hpp"

using namespace kneewalk;
using namespace kneewalk::figures::testing;
namespace fs = std::filesystem;

namespace {

const figures::DatasetContract* declared(const std::string& dataset) {
  for (const figures::FigureContract& c : figures::figure_contracts())
    for (const figures::DatasetContract& d : c.datasets)
      if (c.dataset_name(d.part) == dataset) return &d;
  return nullptr;
}

// Empty when the dataset is declared and the field (a JSON pointer into its sidecar) starts with
// a declared key; otherwise what is wrong.
std::string contract_breach(const std::string& dataset, const std::string& field) {
  const figures::DatasetContract* d = declared(dataset);
  if (!d) return "dataset '" + dataset + "' is declared by no figure contract";
  if (field.size() < 2 || field[0] != '/') return "field '" + field + "' is not a pointer into the sidecar";
  std::string key = field.substr(1, field.find('/', 1) - 1);
  for (std::size_t at; (at = key.find("~1")) != std::string::npos;) key.replace(at, 2, "/");
  for (std::size_t at; (at = key.find("~0")) != std::string::npos;) key.replace(at, 2, "~");
  const auto& keys = d->sidecar_keys;
  if (std::find(keys.begin(), keys.end(), key) == keys.end() &&
      std::find(figures::kWriterSidecarKeys.begin(), figures::kWriterSidecarKeys.end(), key) ==
          figures::kWriterSidecarKeys.end())
    return "key '" + key + "' of " + field + " is not declared for " + dataset + ".csv.json";
  return "";
}

std::vector<std::string> claims_files() {
  std::vector<std::string> files{kSource + "/paper/claims.toml"};
  for (const auto& e : fs::directory_iterator(kSource + "/paper/extra/claims"))
    if (e.path().extension() == ".toml") files.push_back(e.path().string());
  return files;
}

void expect_sidecars_as_declared(const std::string& id, const fs::path& dir) {
  for (const figures::DatasetContract& d : figures::figure_contract(id).datasets) {
    const nlohmann::json side = io::read_sidecar(figures::dataset_path(dir.string(), id, d.part));
    std::set<std::string> written, expected(d.sidecar_keys.begin(), d.sidecar_keys.end());
    for (const auto& [key, value] : side.items()) written.insert(key);
    expected.insert(figures::kWriterSidecarKeys.begin(), figures::kWriterSidecarKeys.end());
    for (const std::string& k : written)
      EXPECT_TRUE(expected.count(k)) << id << d.part << ": writes undeclared key " << k;
    for (const std::string& k : expected) EXPECT_TRUE(written.count(k)) << id << d.part << ": lacks declared key " << k;
  }
}

}  // namespace

TEST(FigureContract, EveryRegistryIdHasAContractAndEveryContractAStage) {
  std::set<std::string> registry, contracts;
  for (const auto& [id, stages] : pipeline::figure_registry()) registry.insert(id);
  for (const figures::FigureContract& c : figures::figure_contracts()) {
    EXPECT_TRUE(contracts.insert(c.id).second) << c.id << " has two contracts";
    ASSERT_FALSE(c.datasets.empty()) << c.id;
    EXPECT_EQ(c.datasets.front().part, "") << c.id << ": the first dataset is <id>.csv, the make target";
  }
  EXPECT_EQ(registry, contracts);
}

TEST(FigureContract, AnUndeclaredPartIsRefused) {
  EXPECT_EQ(figures::dataset_path("d", "fig04", "_sticks"), "d/fig04_sticks.csv");
  EXPECT_THROW(figures::dataset_path("d", "fig10", "_sticks"), std::logic_error);
  EXPECT_THROW(figures::dataset_path("d", "fig99"), std::logic_error);
}

TEST(FigureContract, EveryClaimReadsADeclaredDatasetAndKey) {
  int checked = 0;
  for (const std::string& file : claims_files()) {
    const figures::ClaimsFile claims = figures::load_claims_file(file);
    for (const figures::Claim& c : claims.claims) {
      EXPECT_EQ(contract_breach(c.dataset, c.field), "") << file << ": claim " << c.id;
      ++checked;
    }
    for (const figures::ReportTable& t : claims.tables) {
      EXPECT_EQ(contract_breach(t.dataset, t.field), "") << file << ": table " << t.id;
      ++checked;
    }
  }
  EXPECT_GE(checked, 130);
  // The check can fail: a key, a dataset and a part no contract declares.
  EXPECT_NE(contract_breach("fig10", "/no_such_key/0"), "");
  EXPECT_NE(contract_breach("fig99", "/model"), "");
  EXPECT_NE(contract_breach("fig10_sticks", "/model"), "");
  EXPECT_EQ(contract_breach("fig04_sticks", "/provenance/commit"), "");
}

TEST(FigureContract, WrittenSidecarsCarryExactlyTheDeclaredKeys) {
  for (const char* id :
       {"fig01", "fig02", "fig03", "fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10", "fig11", "fig16"})
    expect_sidecars_as_declared(id, data_of(id).parent_path());
  for (const char* id : {"dfc_region", "dfc_compare"}) expect_sidecars_as_declared(id, extra_data_dir_of(id));
}
