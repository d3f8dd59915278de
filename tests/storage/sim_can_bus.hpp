// SimCanBus: a classic CAN bus for tests, stepped by the test: ports with a bounded transmit
// queue (bxCAN: 3 mailboxes) and a bounded receive queue (frames beyond it are lost, as when a
// reader is slow), arbitration by identifier among the ports' oldest frames, and faults: random
// frame loss, and bus-off of one port (its send() returns kIoError; its queued frames wait, as
// with bxCAN's automatic bus-off recovery). Deterministic for a given seed. Test support only.
#pragma once
#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "hal/can_port.hpp"

namespace rvp::test {

class SimCanBus {
 public:
  class Port final : public hal::CanPort {
   public:
    Port(size_t tx_capacity, size_t rx_capacity) : tx_capacity_(tx_capacity), rx_capacity_(rx_capacity) {}
    Status send(const hal::CanFrame& f) noexcept override {
      if (f.len > 8 || (!f.extended && f.id > 0x7FFu) || f.id > 0x1FFFFFFFu) return Status::kInvalidArgument;
      if (bus_off_) return Status::kIoError;
      if (tx_.size() >= tx_capacity_) return Status::kNoSpace;
      tx_.push_back(f);
      return Status::kOk;
    }
    bool receive(hal::CanFrame* out) noexcept override {
      if (rx_.empty()) return false;
      *out = rx_.front();
      rx_.pop_front();
      return true;
    }
    hal::CanBusState state() const noexcept override {
      return bus_off_ ? hal::CanBusState::kBusOff : hal::CanBusState::kActive;
    }
    void set_bus_off(bool off) { bus_off_ = off; }
    uint64_t rx_overflows() const { return rx_overflows_; }

   private:
    friend class SimCanBus;
    size_t tx_capacity_, rx_capacity_;
    std::deque<hal::CanFrame> tx_, rx_;
    bool bus_off_ = false;
    uint64_t rx_overflows_ = 0;
  };

  explicit SimCanBus(uint64_t seed = 1) : rng_(seed) {}

  Port& add_port(size_t tx_capacity = 3, size_t rx_capacity = 64) {
    ports_.push_back(std::make_unique<Port>(tx_capacity, rx_capacity));
    return *ports_.back();
  }

  void set_drop_probability(double p) { drop_p_ = p; }

  // Puts up to `frames` frames on the wire, one at a time: the lowest identifier among the
  // ports' oldest queued frames wins (a bus-off port does not take part). Each frame reaches
  // every other port's receive queue, or none when the loss fault hits it.
  void step(uint32_t frames) {
    for (uint32_t i = 0; i < frames; ++i) {
      Port* winner = nullptr;
      for (auto& p : ports_) {
        if (p->bus_off_ || p->tx_.empty()) continue;
        if (winner == nullptr || p->tx_.front().id < winner->tx_.front().id) winner = p.get();
      }
      if (winner == nullptr) return;
      const hal::CanFrame f = winner->tx_.front();
      winner->tx_.pop_front();
      ++on_wire_;
      if (drop_p_ > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < drop_p_) {
        ++dropped_;
        continue;
      }
      for (auto& p : ports_) {
        if (p.get() == winner) continue;
        if (p->rx_.size() >= p->rx_capacity_) {
          ++p->rx_overflows_;
          continue;
        }
        p->rx_.push_back(f);
      }
    }
  }

  uint64_t frames_on_wire() const { return on_wire_; }
  uint64_t frames_dropped() const { return dropped_; }

 private:
  std::vector<std::unique_ptr<Port>> ports_;
  std::mt19937_64 rng_;
  double drop_p_ = 0.0;
  uint64_t on_wire_ = 0, dropped_ = 0;
};

}  // namespace rvp::test
