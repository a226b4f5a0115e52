// Uses the installed library: parses a CF, round-trips it and exits 0 when it matches.
#include <iostream>

#include "cfplan/core/contact.h"
#include "cfplan/core/pose.h"

int main() {
  const cfplan::ContactFormation cf = cfplan::ContactFormation::Parse("A.e7-B.f1+A.v3-B.f1");
  const Eigen::Isometry3d X = cfplan::ParsePose("1,2,3,1,0,0,0");
  const bool ok = cf.ToString() == "A.v3-B.f1+A.e7-B.f1" && X.translation().y() == 2.0;
  std::cout << "consumer: " << cf.ToString() << (ok ? " ok" : " MISMATCH") << "\n";
  return ok ? 0 : 1;
}
