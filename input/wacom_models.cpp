#include "input/wacom_models.hpp"

namespace hexpen::input {
namespace {

using P = WacomProtocol;

// The products of the captures in ../shared/data/tablet and their close siblings.
constexpr WacomModel kModels[] = {
    {0x0061, "PenStation2 (PenPartner FT-0203)", P::Graphire, 255, 40},
    {0x0013, "Graphire3", P::Graphire, 511, 80},
    {0x0014, "Graphire3 6x8", P::Graphire, 511, 80},
    {0x0015, "Graphire4 4x5", P::Graphire, 511, 80},
    {0x0016, "Graphire4 6x8", P::Graphire, 511, 80},
    {0x0017, "Bamboo Fun 4x5", P::Graphire, 511, 100},
    {0x0018, "Bamboo Fun 6x8", P::Graphire, 511, 100},
    {0x0065, "Bamboo", P::Graphire, 1023, 100},
    {0x0081, "Graphire Bluetooth", P::GraphireBt, 511, 100},
    {0x0041, "Intuos2 4x5", P::Intuos, 1023, 100},
    {0x0042, "Intuos2 6x8", P::Intuos, 1023, 100},
    {0x00B0, "Intuos3 4x5", P::Intuos, 1023, 200, true},
    {0x00B1, "Intuos3 6x8", P::Intuos, 1023, 200, true},
    {0x00B2, "Intuos3 9x12", P::Intuos, 1023, 200, true},
    {0x00B8, "Intuos4 4x6", P::Intuos, 2047, 200, true},
    {0x00B9, "Intuos4 6x9", P::Intuos, 2047, 200, true},
    {0x00BA, "Intuos4 8x13", P::Intuos, 2047, 200, true},
    {0x00BC, "Intuos4 WL", P::Intuos, 2047, 200, true},
    {0x0026, "Intuos5 touch S", P::Intuos, 2047, 200, true},
    {0x0027, "Intuos5 touch M", P::Intuos, 2047, 200, true},
    {0x0028, "Intuos5 touch L", P::Intuos, 2047, 200, true},
    {0x0314, "Intuos Pro S", P::Intuos, 2047, 200, true},
    {0x0315, "Intuos Pro M", P::Intuos, 2047, 200, true},
    {0x0317, "Intuos Pro L", P::Intuos, 2047, 200, true},
    {0x003F, "Cintiq 21UX", P::Intuos, 1023, 200, true, true},
    {0x00CC, "Cintiq 21UX2", P::Intuos, 2047, 200, true},
    {0x00C6, "Cintiq 12WX", P::Intuos, 1023, 200, true},
    {0x00FA, "Cintiq 22HD", P::Intuos, 2047, 200, true},
    {0x005B, "Cintiq 22HDT", P::Intuos, 2047, 200, true},
    {0x00F4, "Cintiq 24HD", P::Intuos, 2047, 200, true},
    {0x00F8, "Cintiq 24HD touch", P::Intuos, 2047, 200, true},
    {0x0057, "DTK2241", P::Intuos, 2047, 200, true},
    {0x00D4, "Bamboo Pen 4x5", P::Bpt, 1023, 100, false, false, 15},
    {0x00D1, "Bamboo Pen & Touch", P::Bpt, 1023, 100, false, false, 15},
    {0x0302, "Intuos PT S", P::Bpt, 1023, 100, false, false, 16},
    {0x0303, "Intuos PT M", P::Bpt, 1023, 100, false, false, 16},
    {0x030E, "Intuos S", P::Bpt, 1023, 100, false, false, 16},
    {0x0323, "Intuos M", P::Bpt, 1023, 100, false, false, 16},
    {0x00CE, "DTU-2231", P::Dtu, 511, 100},
    {0x00FB, "DTU-1031", P::Dtus, 1023, 100},
};

}  // namespace

const WacomModel* find_wacom_model(std::uint16_t product) {
  for (const auto& m : kModels)
    if (m.product == product) return &m;
  return nullptr;
}

}  // namespace hexpen::input
