#include "input/pen_report_decoder.hpp"

#include "input/hid_descriptor.hpp"
#include "input/hid_pen_decoder.hpp"
#include "input/wacom_bpt_decoder.hpp"
#include "input/wacom_dtu_decoder.hpp"
#include "input/wacom_graphire_decoder.hpp"
#include "input/wacom_intuos_decoder.hpp"

namespace hexpen::input {

std::unique_ptr<PenReportDecoder> make_pen_report_decoder(std::uint16_t vendor, std::uint16_t product,
                                                          std::span<const std::uint8_t> report_descriptor,
                                                          const std::string& source) {
  // A descriptor that describes a pen wins: that is what newer devices (and the kernel's
  // wacom driver for them) go by.
  auto generic = std::make_unique<HidPenDecoder>(parse_hid_descriptor(report_descriptor, source));
  if (generic->has_pen()) return generic;
  const WacomModel* model = vendor == kWacomVendor ? find_wacom_model(product) : nullptr;
  if (!model) return nullptr;
  switch (model->protocol) {
    case WacomProtocol::Graphire:
    case WacomProtocol::GraphireBt:
      return std::make_unique<WacomGraphireDecoder>(*model);
    case WacomProtocol::Intuos:
      return std::make_unique<WacomIntuosDecoder>(*model);
    case WacomProtocol::Bpt:
      return std::make_unique<WacomBptDecoder>(*model);
    case WacomProtocol::Dtu:
    case WacomProtocol::Dtus:
      return std::make_unique<WacomDtuDecoder>(*model);
  }
  return nullptr;
}

}  // namespace hexpen::input
