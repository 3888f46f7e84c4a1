#pragma once
// Wacom USB tablets whose pen reports are not self-describing, with the protocol each speaks
// and the ranges the Linux wacom driver's device table gives them.
#include <cstdint>
#include <string_view>

namespace hexpen::input {

enum class WacomProtocol {
  Graphire,    // Graphire 1-4, Bamboo Fun/One (wacom_graphire_irq), report ID 2
  GraphireBt,  // Graphire Bluetooth ("Pen Tablet"), report ID 3, 9-bit pressure
  Intuos,      // Intuos 1-5, Intuos Pro, Cintiq, DTK (wacom_intuos_irq)
  Bpt,         // Bamboo Pen & Touch, Intuos PT / Intuos S-M 2015 (wacom_bpt_pen)
  Dtu,         // DTU-2231 and kin (wacom_dtu_irq)
  Dtus,        // DTU-1031 and kin (wacom_dtus_irq), report ID 17
};

struct WacomModel {
  std::uint16_t product;
  std::string_view name;
  WacomProtocol protocol;
  int pressure_max;
  int units_per_mm;
  bool intuos3_or_later = false;  // Intuos: 17-bit coordinates, 6-bit distance
  bool needs_ready_bit = false;   // Intuos: the first Cintiq counts data only with bit 0x40
  int distance_max = 0;           // Bpt: hover distance is reported inverted from this
};

constexpr std::uint16_t kWacomVendor = 0x056a;

// The model of a Wacom product ID that speaks a vendor protocol, or null.
const WacomModel* find_wacom_model(std::uint16_t product);

}  // namespace hexpen::input
