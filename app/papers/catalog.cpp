#include "app/papers/catalog.hpp"

#include "app/papers/ferrara2015/ferrara2015.hpp"
#include "app/papers/galicki2015/galicki2015.hpp"
#include "app/papers/wang2020/wang2020.hpp"

namespace robosmc::app {

const std::vector<Reproduction>& reproductions() {
  static const std::vector<Reproduction> papers = {
      {"wang2020",
       "FFOTSMC family with the SPO: SISO axis (§4.1) and 7-DOF arm Table 2 (§4.2), one run "
       "and over 30 draws of q(0)",
       reproduce_wang2020, "scenarios/tuning/wang2020_fair_gains.yaml"},
      {"galicki2015",
       "Galicki 2015 experiments 1-3 on EDDA (STAND-IN theta), first-order SMC baseline, "
       "sample-step sweep, differentiator table, verdicts; experiment 3 over 50 noise seeds",
       reproduce_galicki2015, "scenarios/tuning/galicki2015_fair_gains.yaml"},
      {"ferrara2015",
       "ISSOSM vs SSOSM vs PD on the COMAU SMART3-S2 stand-in: ||e||_RMS (43) over 10 seeds, "
       "Table III's ordering over 200",
       reproduce_ferrara2015, "scenarios/tuning/ferrara2015_fair_gains.yaml"},
  };
  return papers;
}

}  // namespace robosmc::app
