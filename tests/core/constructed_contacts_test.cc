// The generator of constructed contact cases, judged by identification, penetration and dofs.

#include <iostream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "cfplan/core/dof.h"
#include "cfplan/core/identification.h"
#include "cfplan/core/penetration.h"
#include "cfplan/core/pose.h"
#include "test_utilities/constructed_contacts.h"

namespace cfplan {
namespace {

using testing::ConstructedCase;
using testing::ConstructedCaseGenerator;

// The first disagreement of one case with the library, or "".
std::string Disagreement(const ConstructedCaseGenerator& g, const ConstructedCase& c) {
  const ContactPair& pair = g.pair(c.pair);
  const Identification id = Identify(pair, c.X_BA);
  const bool global = HasGlobalOverlap(pair, c.X_BA);
  if (c.penetrating) {
    if (!global) return "penetrating pose without global overlap (CF '" + id.cf.ToString() + "')";
    return "";
  }
  if (id.cf != c.cf)
    return "identified '" + id.cf.ToString() + "', expected '" + c.cf.ToString() + "'";
  if (!id.degenerate.empty()) return "degenerate contact " + id.degenerate[0].ToString();
  if (HasLocalPenetration(pair, c.cf, c.X_BA)) return "local penetration";
  if (global) return "global overlap";
  if (!c.cf.empty()) {
    const int dof = ComputeDof(pair, c.cf, c.X_BA).total;
    if (dof != c.dof) return "dof " + std::to_string(dof) + ", expected " + std::to_string(c.dof);
  }
  return "";
}

TEST(ConstructedContacts, EveryCaseAgreesWithIdentificationPenetrationAndDofs) {
  const ConstructedCaseGenerator generator;
  const std::vector<ConstructedCase> cases = generator.Generate(11, 1);
  std::map<std::string, int> count, failed;
  std::map<std::string, std::string> example;
  int disagreements = 0;
  for (const ConstructedCase& c : cases) {
    count[c.family]++;
    const std::string why = Disagreement(generator, c);
    if (why.empty()) continue;
    ++disagreements;
    const std::string key = c.family + " d=" + std::to_string(c.displacement);
    if (failed[key]++ == 0) {
      example[key] = generator.pair_name(c.pair) + " at " + PoseToText(c.X_BA) + ": " + why;
    }
  }
  for (const auto& [family, n] : count) std::cout << "  " << family << ": " << n << "\n";
  // Every PC type with B's element in every neighbourhood it can have without penetrating (a
  // face or an edge of A cannot rest on a concave edge of B, nor on a vertex of B where concave
  // edges meet), the tilted copies, and the corner families of two and three PCs.
  EXPECT_GE(cases.size(), 100000u);
  std::vector<std::string> required;
  for (const char* type : {"f-f", "e-f", "v-f"}) {
    for (const char* where : {"interior", "outer boundary", "hole rim", "concave edge",
                              "concave-convex vertex", "concave corner"}) {
      required.push_back(std::string(type) + "/" + where);
    }
  }
  for (const char* type : {"f-e", "e-e-c"}) {
    for (const char* where : {"outer boundary", "hole rim", "concave-convex vertex"}) {
      required.push_back(std::string(type) + "/" + where);
    }
  }
  required.push_back("f-v/convex corner");
  for (const char* where : {"interior", "outer boundary", "hole rim", "concave edge"}) {
    for (const char* type : {"f-f", "e-f", "f-e"}) {
      if (std::string(type) == "f-e" && std::string(where) != "outer boundary" &&
          std::string(where) != "hole rim") {
        continue;
      }
      required.push_back(std::string(type) + "/" + where + " tilted");
    }
  }
  for (const char* family :
       {"f-f+f-f/concave edge", "e-f+f-f/concave edge", "f-f+v-f/concave edge",
        "v-f+v-f/concave edge", "e-f+v-f/concave edge", "f-f+f-f+f-f/concave corner",
        "e-f+e-f+f-f/concave corner", "v-f+v-f+v-f/concave corner"}) {
    required.push_back(family);
  }
  for (const std::string& family : required) EXPECT_GE(count[family], 40) << family;
  for (const auto& [key, n] : failed)
    std::cout << "FAIL " << key << " x" << n << ": " << example[key] << "\n";
  std::cout << cases.size() << " cases, " << disagreements << " disagreements\n";
  EXPECT_EQ(disagreements, 0);
}

}  // namespace
}  // namespace cfplan
