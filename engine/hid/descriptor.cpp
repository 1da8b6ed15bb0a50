#include "engine/hid/descriptor.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "engine/hid/hid_error.hpp"

namespace sks::hid {

namespace {

// hid-core's limits (HID_MAX_USAGES, HID_MAX_BUFFER_SIZE, the 256-bit field limit).
constexpr std::uint32_t max_usages = 12288;
constexpr std::uint32_t max_report_bits = 16384u * 8u;
constexpr std::uint32_t max_field_bits = 256;
constexpr std::size_t max_push_depth = 16;
constexpr std::size_t max_collection_depth = 256;

struct Globals {
  std::uint32_t usage_page = 0;
  std::int64_t logical_min = 0;
  std::int64_t logical_max = 0;
  std::int64_t physical_min = 0;
  std::int64_t physical_max = 0;
  std::int32_t unit_exponent = 0;
  std::uint32_t unit = 0;
  std::uint32_t report_size = 0;
  std::uint32_t report_count = 0;
  std::uint32_t report_id = 0;
};

struct Usage {
  std::uint32_t value = 0;
  bool extended = false;  // given as 32 bits: its page is its own, never replaced
};

struct Locals {
  std::vector<Usage> usages;
  std::uint32_t usage_min = 0;
  bool have_usage_min = false;
  int delimiter_depth = 0;
  int delimiter_branch = 0;
};

struct Item {
  std::uint8_t type = 0;  // 0 main, 1 global, 2 local, 3 reserved
  std::uint8_t tag = 0;
  std::uint32_t size = 0;  // data bytes: 0, 1, 2 or 4
  std::uint32_t udata = 0;
  std::int32_t sdata = 0;
};

class Parser {
 public:
  explicit Parser(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  ReportLayout run() {
    while (pos_ < bytes_.size()) {
      item_start_ = pos_;
      const std::uint8_t prefix = bytes_[pos_];
      if (prefix == 0xfe) {
        skip_long_item();
        continue;
      }
      Item item;
      item.type = static_cast<std::uint8_t>((prefix >> 2) & 3);
      item.tag = static_cast<std::uint8_t>(prefix >> 4);
      const std::uint32_t code = prefix & 3u;
      item.size = code == 3 ? 4 : code;
      if (bytes_.size() - pos_ - 1 < item.size) fail("item 0x" + hex(prefix) + " is cut off by the end of the descriptor");
      for (std::uint32_t i = 0; i < item.size; ++i) item.udata |= static_cast<std::uint32_t>(bytes_[pos_ + 1 + i]) << (8 * i);
      item.sdata = sign_extend(item.udata, item.size);
      pos_ += 1 + item.size;
      switch (item.type) {
        case 0: main_item(item); break;
        case 1: global_item(item); break;
        case 2: local_item(item); break;
        default: warn("reserved item type (prefix 0x" + hex(prefix) + ") ignored");
      }
    }
    if (!open_.empty()) {
      item_start_ = bytes_.size();
      warn(std::to_string(open_.size()) + " collection(s) not closed at the end");
    }
    if (locals_.delimiter_depth != 0) warn("a delimiter set is not closed at the end");
    return std::move(layout_);
  }

 private:
  static std::int32_t sign_extend(std::uint32_t value, std::uint32_t size) {
    switch (size) {
      case 1: return static_cast<std::int8_t>(value);
      case 2: return static_cast<std::int16_t>(value);
      case 4: return static_cast<std::int32_t>(value);
      default: return 0;
    }
  }

  static std::string hex(std::uint32_t value) {
    static const char digits[] = "0123456789abcdef";
    std::string out;
    do {
      out.insert(out.begin(), digits[value & 15]);
      value >>= 4;
    } while (value != 0);
    if (out.size() % 2) out.insert(out.begin(), '0');
    return out;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw HidError("descriptor byte " + std::to_string(item_start_) + ": " + what);
  }
  void warn(const std::string& what) {
    // A fuzzed descriptor can be thousands of faults; a few name the problem well enough.
    if (layout_.warnings.size() < 32) layout_.warnings.push_back("descriptor byte " + std::to_string(item_start_) + ": " + what);
  }

  void skip_long_item() {
    if (bytes_.size() - pos_ < 3) fail("long item is cut off by the end of the descriptor");
    const std::size_t size = bytes_[pos_ + 1];
    if (bytes_.size() - pos_ - 3 < size) fail("long item is cut off by the end of the descriptor");
    warn("long item (tag 0x" + hex(bytes_[pos_ + 2]) + ") ignored: no usage defines one");
    pos_ += 3 + size;
  }

  void global_item(const Item& item) {
    switch (item.tag) {
      case 0: globals_.usage_page = item.udata; break;
      case 1: globals_.logical_min = item.sdata; break;
      case 2: globals_.logical_max = globals_.logical_min < 0 ? item.sdata : static_cast<std::int64_t>(item.udata); break;
      case 3: globals_.physical_min = item.sdata; break;
      case 4: globals_.physical_max = globals_.physical_min < 0 ? item.sdata : static_cast<std::int64_t>(item.udata); break;
      case 5:
        // Both encodings are in the wild: the spec's nibble (0x0d = -3) and a whole signed byte (0xfd).
        globals_.unit_exponent = (item.udata & ~0xfu) == 0 ? sign_extend_nibble(item.udata) : item.sdata;
        break;
      case 6: globals_.unit = item.udata; break;
      case 7:
        if (item.udata > max_field_bits) fail("Report Size " + std::to_string(item.udata) + " is over 256 bits");
        globals_.report_size = item.udata;
        break;
      case 8:
        if (item.udata == 0 || item.udata > 255) fail("Report ID " + std::to_string(item.udata) + " is not 1..255");
        globals_.report_id = item.udata;
        layout_.uses_report_ids = true;
        break;
      case 9:
        if (item.udata > max_usages) fail("Report Count " + std::to_string(item.udata) + " is over 12288");
        globals_.report_count = item.udata;
        break;
      case 10:
        if (stack_.size() >= max_push_depth) fail("Push nested deeper than " + std::to_string(max_push_depth));
        stack_.push_back(globals_);
        break;
      case 11:
        if (stack_.empty()) fail("Pop without a Push");
        globals_ = stack_.back();
        stack_.pop_back();
        break;
      default: warn("unknown global item tag " + std::to_string(item.tag) + " ignored");
    }
  }

  static std::int32_t sign_extend_nibble(std::uint32_t value) {
    return (value & 8u) ? static_cast<std::int32_t>(value) - 16 : static_cast<std::int32_t>(value);
  }

  std::uint32_t paged(const Item& item) const {
    return item.size == 4 ? item.udata : (globals_.usage_page << 16) | (item.udata & 0xffffu);
  }

  void add_usage(std::uint32_t value, bool extended) {
    if (locals_.usages.size() >= max_usages) {
      warn("more than 12288 usages in one item; the rest are ignored");
      return;
    }
    locals_.usages.push_back({value, extended});
  }

  void local_item(const Item& item) {
    // In a delimiter set only the first usage counts (the others are alternatives), as in the kernel.
    const bool alternative = locals_.delimiter_depth > 0 && locals_.delimiter_branch > 1;
    switch (item.tag) {
      case 0:
        if (locals_.delimiter_depth > 0) ++locals_.delimiter_branch;
        if (locals_.delimiter_depth > 0 && locals_.delimiter_branch > 1) break;
        add_usage(paged(item), item.size == 4);
        break;
      case 1:
        if (alternative) break;
        locals_.usage_min = paged(item);
        locals_.have_usage_min = true;
        break;
      case 2: {
        if (alternative) break;
        if (!locals_.have_usage_min) {
          warn("Usage Maximum without a Usage Minimum ignored");
          break;
        }
        const std::uint32_t max = paged(item);
        // Across a page boundary the range means nothing; the kernel counts within the raw values.
        for (std::uint64_t u = locals_.usage_min; u <= max; ++u) {
          if (locals_.usages.size() >= max_usages) {
            warn("Usage Minimum..Maximum longer than 12288 usages; the rest are ignored");
            break;
          }
          locals_.usages.push_back({static_cast<std::uint32_t>(u), item.size == 4});
        }
        locals_.have_usage_min = false;
        break;
      }
      case 10:
        if (item.udata == 1) {
          if (locals_.delimiter_depth > 0) fail("nested delimiter set");
          locals_.delimiter_depth = 1;
          locals_.delimiter_branch = 0;
        } else if (item.udata == 0) {
          if (locals_.delimiter_depth == 0) fail("delimiter close without an open");
          locals_.delimiter_depth = 0;
        } else {
          warn("delimiter value " + std::to_string(item.udata) + " ignored");
        }
        break;
      case 3: case 4: case 5: case 7: case 8: case 9:
        break;  // designators and strings: nothing a decoder needs
      default: warn("unknown local item tag " + std::to_string(item.tag) + " ignored");
    }
  }

  // HID 1.11 §6.2.2.8: usages without their own page take the page current at the main item. A page
  // set after some usages re-pages them from the last back to the first one already on that page.
  void concatenate_last_usage_page() {
    for (std::size_t i = locals_.usages.size(); i-- > 0;) {
      Usage& u = locals_.usages[i];
      if (u.extended) continue;
      if ((u.value >> 16) == globals_.usage_page) break;
      u.value = (globals_.usage_page << 16) | (u.value & 0xffffu);
    }
  }

  void main_item(const Item& item) {
    switch (item.tag) {
      case 8: add_field(ReportKind::input, item.udata); break;
      case 9: add_field(ReportKind::output, item.udata); break;
      case 11: add_field(ReportKind::feature, item.udata); break;
      case 10: {
        if (open_.size() >= max_collection_depth) fail("collections nested deeper than " + std::to_string(max_collection_depth));
        concatenate_last_usage_page();
        Collection c;
        c.type = static_cast<std::uint8_t>(item.udata & 0xffu);
        c.usage = locals_.usages.empty() ? 0 : locals_.usages.front().value;
        c.parent = open_.empty() ? -1 : open_.back();
        layout_.collections.push_back(c);
        open_.push_back(static_cast<int>(layout_.collections.size() - 1));
        break;
      }
      case 12:
        if (open_.empty()) fail("End Collection without a Collection");
        open_.pop_back();
        break;
      default: warn("unknown main item tag " + std::to_string(item.tag) + " ignored");
    }
    locals_ = Locals{};
  }

  Report& report(ReportKind kind, std::uint8_t id) {
    for (Report& r : layout_.reports)
      if (r.kind == kind && r.id == id) return r;
    Report r;
    r.kind = kind;
    r.id = id;
    layout_.reports.push_back(std::move(r));
    return layout_.reports.back();
  }

  void add_field(ReportKind kind, std::uint32_t data) {
    concatenate_last_usage_page();
    Report& r = report(kind, static_cast<std::uint8_t>(globals_.report_id));
    const std::uint64_t bits = static_cast<std::uint64_t>(globals_.report_size) * globals_.report_count;
    if (r.bit_length + bits > max_report_bits) fail("report " + std::to_string(r.id) + " grows over 16384 bytes");
    Field f;
    f.bit_offset = r.bit_length;
    f.bit_size = globals_.report_size;
    f.count = globals_.report_count;
    f.flags = data;
    f.logical_min = globals_.logical_min;
    f.logical_max = globals_.logical_max;
    if (globals_.physical_min == 0 && globals_.physical_max == 0) {
      f.physical_min = f.logical_min;
      f.physical_max = f.logical_max;
    } else {
      f.physical_min = globals_.physical_min;
      f.physical_max = globals_.physical_max;
    }
    f.unit = globals_.unit;
    f.unit_exponent = globals_.unit_exponent;
    f.collection = open_.empty() ? -1 : open_.back();
    r.bit_length += static_cast<std::uint32_t>(bits);
    if (locals_.usages.empty() || bits == 0) return;  // padding: it only moves the offset
    const std::size_t keep = f.is_variable() ? std::min<std::size_t>(locals_.usages.size(), f.count) : locals_.usages.size();
    f.usages.reserve(keep);
    for (std::size_t i = 0; i < keep; ++i) f.usages.push_back(locals_.usages[i].value);
    if (f.logical_max < f.logical_min)
      warn("logical range " + std::to_string(f.logical_min) + ".." + std::to_string(f.logical_max) + " is inverted");
    r.fields.push_back(std::move(f));
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  std::size_t item_start_ = 0;
  Globals globals_;
  Locals locals_;
  std::vector<Globals> stack_;
  std::vector<int> open_;
  ReportLayout layout_;
};

}  // namespace

ReportLayout parse_descriptor(std::span<const std::uint8_t> descriptor) { return Parser(descriptor).run(); }

}  // namespace sks::hid
