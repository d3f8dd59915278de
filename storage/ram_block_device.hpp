// RamBlockDevice — a hal::BlockDevice over a caller-provided RAM image, with power-cut injection
// (STYLE.md §16). Used by the power-loss tests, by host tools that build logs in memory, and as a
// stand-in medium on targets without a card.
//
// Power cut: arm_power_cut(n, mode, k) makes the n-th write() call (0-based, counted since
// construction) the last thing the device does: kDropWrite — nothing of it lands; kWholeWrite —
// all of it lands; kTornWrite — its first k bytes land and the rest of the addressed sectors keep
// their old contents. That call and every later call return kPowerLost. The image is then what
// a reboot would find; build a new device on it to "reboot".
// Calling context: one thread. RAM: the image (sector_count x 512 B, caller-owned) + ~40 B.
#pragma once
#include <cstdint>

#include "hal/block_device.hpp"
#include "hal/status.hpp"

namespace rvp::storage {

enum class PowerCut : uint8_t { kDropWrite, kWholeWrite, kTornWrite };

class RamBlockDevice final : public hal::BlockDevice {
 public:
  RamBlockDevice(uint8_t* image, uint32_t sector_count, uint32_t preferred_write_sectors = 8) noexcept;

  uint32_t sector_count() const noexcept override { return sector_count_; }
  uint32_t preferred_write_sectors() const noexcept override { return preferred_; }
  [[nodiscard]] Status read(uint32_t first_sector, uint8_t* dst, uint32_t count) noexcept override;
  [[nodiscard]] Status write(uint32_t first_sector, const uint8_t* src, uint32_t count) noexcept override;
  [[nodiscard]] Status sync() noexcept override;

  // Arms one power cut (replaces an earlier one). Complexity O(1). Callable from: the device user.
  void arm_power_cut(uint32_t at_write, PowerCut mode, uint32_t torn_bytes = 0) noexcept;

  bool power_lost() const noexcept { return dead_; }
  uint32_t writes() const noexcept { return writes_; }  // write() calls so far (incl. the cut one)
  uint32_t syncs() const noexcept { return syncs_; }    // successful sync() calls
  const uint8_t* image() const noexcept { return image_; }

 private:
  uint8_t* image_;
  uint32_t sector_count_;
  uint32_t preferred_;
  uint32_t writes_{0};
  uint32_t syncs_{0};
  bool armed_{false};
  bool dead_{false};
  uint32_t cut_at_{0};
  PowerCut cut_mode_{PowerCut::kDropWrite};
  uint32_t torn_bytes_{0};
};

}  // namespace rvp::storage
