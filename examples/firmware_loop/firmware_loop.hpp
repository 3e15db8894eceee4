// The firmware's control loop, as it would run on a flight controller, apart from the
// platform (clock, console): at the controller's fixed rate it
//   1. reads the estimator's state: attitude quaternion, gyro rates, position, velocity;
//   2. converts the quaternion to the header's ZYX Euler angles and calls
//      update_body_rates() with the gyro rates as they are;
//   3. turns the command into normalised motor commands through the thrust curve
//      (Controller::motor_outputs) and writes them to the four ESCs;
//   4. reports, every kReportEvery updates, the time the update took.
// Here the "hardware" is VehicleModel. Returns 0 when the vehicle reached the reference
// (position error below 5 cm at the end, every command finite and within [0, 1]).
//
// Platform: a type with
//   static std::uint32_t now_ns();         a free-running clock [ns] (wraps)
//   static void write(const char* text);   the console
#ifndef FIRMWARE_LOOP_FIRMWARE_LOOP_HPP
#define FIRMWARE_LOOP_FIRMWARE_LOOP_HPP

#include <cmath>
#include <cstdint>

#include "quad.hpp"
#include "vehicle_model.hpp"

namespace firmware_loop {

// Integer text without printf (a bare-metal C library may have no float formatting).
class Line {
 public:
  Line& text(const char* s) {
    while (*s && n_ < kSize - 1) buf_[n_++] = *s++;
    buf_[n_] = '\0';
    return *this;
  }
  Line& number(long v) {
    char tmp[24];
    int k = 0;
    const bool neg = v < 0;
    unsigned long u = neg ? 0ul - static_cast<unsigned long>(v) : static_cast<unsigned long>(v);
    do {
      tmp[k++] = static_cast<char>('0' + u % 10ul);
      u /= 10ul;
    } while (u != 0ul);
    if (neg) tmp[k++] = '-';
    char s[26];
    int m = 0;
    s[m++] = ' ';
    while (k > 0) s[m++] = tmp[--k];
    s[m] = '\0';
    return text(s);
  }
  const char* str() const { return buf_; }

 private:
  static constexpr int kSize = 200;
  char buf_[kSize] = {};
  int n_ = 0;
};

constexpr float kFlightTime = 6.0f;  // [s]
constexpr int kReportEvery = 250;

template <class Platform>
int run_firmware_loop() {
  quad::Controller controller;
  VehicleModel vehicle;
  const float h = quad::Controller::kSamplePeriod;
  const int updates = static_cast<int>(kFlightTime / h + 0.5f);
  // Hold (0.5, -0.5, 1) m at yaw 0.3 rad; the controller's ramp-in starts from the vehicle.
  const quad::Reference ref{{0.5f, -0.5f, 1.0f}, {0, 0, 0}, {0, 0, 0}, 0.3f, 0, 0};
  std::uint32_t worst_ns = 0, total_ns = 0;
  bool ok = true;
  Platform::write("firmware_loop: quad.hpp (float) at a fixed rate, quaternion + gyro in, thrust-curve motor commands out\n");
  for (int k = 0; k < updates; ++k) {
    // 1-2. The estimator's state into the controller's form.
    const VehicleState& s = vehicle.state();
    float euler[3];
    quad::euler_from_quaternion(s.quaternion, euler);
    const float x_b[12] = {euler[0],      s.gyro[0],     euler[1],      s.gyro[1],     euler[2],      s.gyro[2],
                           s.position[0], s.velocity[0], s.position[1], s.velocity[1], s.position[2], s.velocity[2]};
    const std::uint32_t start = Platform::now_ns();
    const quad::Command cmd = controller.update_body_rates(x_b, ref);
    // 3. Normalised commands for the ESCs.
    const quad::MotorOutputs out = controller.motor_outputs(cmd);
    const std::uint32_t took = Platform::now_ns() - start;
    if (took > worst_ns) worst_ns = took;
    total_ns += took;
    for (int i = 0; i < 4; ++i) ok = ok && std::isfinite(out.command[i]) && out.command[i] >= 0 && out.command[i] <= 1;
    ok = ok && (cmd.status & quad::kStatusNonFiniteInput) == 0u;
    vehicle.step(out.command, h);  // the ESCs and the airframe
    // 4. Report.
    if (k % kReportEvery == 0 || k == updates - 1) {
      Line l;
      l.text("update").number(k).text(" t_ms").number(static_cast<long>(1000.0f * k * h + 0.5f));
      l.text(" pos_mm").number(std::lround(1000 * s.position[0])).number(std::lround(1000 * s.position[1]))
          .number(std::lround(1000 * s.position[2]));
      l.text(" status").number(static_cast<long>(cmd.status)).text(" motor_permille");
      for (int i = 0; i < 4; ++i) l.number(std::lround(1000 * out.command[i]));
      l.text(" update_ns").number(static_cast<long>(took)).text("\n");
      Platform::write(l.str());
    }
  }
  const VehicleState& s = vehicle.state();
  float e2 = 0;
  for (int i = 0; i < 3; ++i) e2 += (s.position[i] - ref.position[i]) * (s.position[i] - ref.position[i]);
  const long error_mm = std::lround(1000 * std::sqrt(e2));
  Line l;
  l.text("done: updates").number(updates).text(" mean_update_ns").number(static_cast<long>(total_ns / static_cast<std::uint32_t>(updates)))
      .text(" worst_update_ns").number(static_cast<long>(worst_ns)).text(" final_error_mm").number(error_mm)
      .text(ok && error_mm < 50 ? " PASS\n" : " FAIL\n");
  Platform::write(l.str());
  return ok && error_mm < 50 ? 0 : 1;
}

}  // namespace firmware_loop

#endif  // FIRMWARE_LOOP_FIRMWARE_LOOP_HPP
