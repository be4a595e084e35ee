#pragma once
// The Sod shock tube (docs/verification.md Flow 3) on a long thin box, as a function the default test
// and the finer validation test share.
namespace del::fluid::test {

struct SodResult {
  int nx = 0;
  double h = 0;
  double l1_rho = 0;  ///< L1 error of density over 0 <= x <= 1
  double shock = 0, shock_exact = 0;
  double contact = 0, contact_exact = 0;
  double tail = 0, tail_exact = 0;
  double seconds = 0;
  long nodes = 0;
};

/// Runs Sod to t = 0.2 on nx x 2 x 2 cubes of size 1/nx (slip walls all round: no wave reaches
/// the ends by t = 0.2) with the default options but `cfl`. `perturb` > 0 moves interior nodes
/// randomly by that fraction of a cell (the stations then average nodes of one x index).
[[nodiscard]] SodResult run_sod(int nx, double cfl, bool lumped_mass = false, double perturb = 0.0);

}  // namespace del::fluid::test
