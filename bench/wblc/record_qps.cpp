// wblc_record_qps SCENARIO OUT_DIR: run the scenario's stand-up closed loop and
// save the WBLC QP of 20 chosen ticks (cap ramp, hanging, release, stand-up move,
// hold) as OUT_DIR/wblc_draco2_stand_tNNNNN.qp for test/qp's replay test.
#include <cstdio>
#include <iostream>

#include "sim_driver.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: wblc_record_qps SCENARIO OUT_DIR\n";
    return 2;
  }
  try {
    wblc_bench::SimDriver sim(argv[1]);
    const double times[] = {0.2, 0.5, 1.0, 1.5, 2.5, 4.0, 6.0, 6.05, 6.2, 6.5, 7.0, 7.25, 7.5, 7.75, 8.0, 8.5, 9.0, 10.0, 15.0, 20.0};
    std::size_t next = 0;
    const double dt = sim.sc.physics.control_period;
    while (next < std::size(times)) {
      sim.tick();
      const double t = sim.in.time;  // time of the tick that built the QP
      if (t + 0.5 * dt >= times[next]) {
        char name[64];
        std::snprintf(name, sizeof name, "/wblc_draco2_stand_t%05d.qp", static_cast<int>(t * 1000 + 0.5));
        const auto& dyn = sim.ctrl.wblc().dynamicWbc();
        pb::qp::saveProblem(std::string(argv[2]) + name, dyn.problem());
        std::cout << name + 1 << ": status " << pb::qp::toString(dyn.status) << ", iterations " << dyn.iterations << "\n";
        ++next;
      }
    }
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
