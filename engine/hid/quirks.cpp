#include "engine/hid/quirks.hpp"

#include <array>

namespace sks::hid {

namespace {

constexpr std::array<std::uint8_t, 2> wacom_tablet_mode = {0x02, 0x02};
constexpr std::array<std::uint8_t, 3> xppen_vendor_mode = {0x02, 0xb0, 0x04};
constexpr std::array<std::uint8_t, 1> uclogic_string_200 = {200};

// Sources: ../shared/notes/hid.md §4.5 (values past the declared maxima in the DIGImend dumps),
// OpenTabletDriver's configurations (mode-switch reports), hid-uclogic (string descriptor 200).
constexpr std::array<Quirk, 4> table = {{
    {0x28bd, 0x0075, "", "XP-Pen G430: pressure reaches 2047 against a declared maximum of 1023", 0, 0, 0, 2047,
     ModeSwitch::none, {}, 0},
    {0x28bd, 0x0905, "", "XP-Pen Deco 01 V2: output report 02 b0 04 switches to the vendor mode", 0, 0, 0, 0,
     ModeSwitch::output_report, xppen_vendor_mode, 0},
    {0x056a, 0x037a, "", "Wacom CTL-472: feature report 02 02 selects the tablet mode", 0, 0, 0, 0,
     ModeSwitch::feature_report, wacom_tablet_mode, 0},
    {0x256c, 0, "HUION_", "Huion: reading string descriptor 200 unlocks the full-resolution UC-Logic v2 mode", 0, 0, 0,
     0, ModeSwitch::string_descriptor, uclogic_string_200, 100000},
}};

}  // namespace

std::span<const Quirk> quirk_table() { return table; }

const Quirk* find_quirk(std::uint16_t vendor, std::uint16_t product, std::string_view firmware) {
  for (const Quirk& q : table)
    if (q.vendor == vendor && (q.product == 0 || q.product == product) && firmware.starts_with(q.firmware_prefix)) return &q;
  return nullptr;
}

}  // namespace sks::hid
