#include <limits>

#include <xxhash.h>

#include "engine/journal/byte_io.hpp"
#include "engine/journal/journal_format.hpp"

namespace sks::journal {

namespace {

using input::EventKind;
using input::InputEvent;

std::uint64_t checksum(std::span<const std::uint8_t> bytes) { return XXH64(bytes.data(), bytes.size(), 0x5353u); }

// Bits of the field mask: which fields differ from the previous event.
enum FieldBit : std::uint32_t {
  bit_pen_flags = 1u << 0,
  bit_button = 1u << 1,
  bit_mods = 1u << 2,
  bit_x = 1u << 3,
  bit_y = 1u << 4,
  bit_pressure = 1u << 5,
  bit_tilt_x = 1u << 6,
  bit_tilt_y = 1u << 7,
  bit_key = 1u << 8,
  bit_time = 1u << 9,
  all_bits = (1u << 10) - 1,
};

std::uint32_t changed_fields(const InputEvent& e, const InputEvent& prev) {
  std::uint32_t mask = 0;
  if (e.pen_flags != prev.pen_flags) mask |= bit_pen_flags;
  if (e.button != prev.button) mask |= bit_button;
  if (e.mods != prev.mods) mask |= bit_mods;
  if (e.x != prev.x) mask |= bit_x;
  if (e.y != prev.y) mask |= bit_y;
  if (e.pressure != prev.pressure) mask |= bit_pressure;
  if (e.tilt_x != prev.tilt_x) mask |= bit_tilt_x;
  if (e.tilt_y != prev.tilt_y) mask |= bit_tilt_y;
  if (e.key != prev.key) mask |= bit_key;
  if (e.time_us != prev.time_us) mask |= bit_time;
  return mask;
}

void encode_event(ByteWriter& w, const InputEvent& e, const InputEvent& prev) {
  const std::uint32_t mask = changed_fields(e, prev);
  w.u8(static_cast<std::uint8_t>(e.kind));
  w.varint(e.tick - prev.tick);
  w.varint(mask);
  if (mask & bit_pen_flags) w.u8(e.pen_flags);
  if (mask & bit_button) w.u8(e.button);
  if (mask & bit_mods) w.u8(e.mods);
  if (mask & bit_x) w.zigzag(std::int64_t{e.x} - prev.x);
  if (mask & bit_y) w.zigzag(std::int64_t{e.y} - prev.y);
  if (mask & bit_pressure) w.zigzag(std::int64_t{e.pressure} - prev.pressure);
  if (mask & bit_tilt_x) w.zigzag(std::int64_t{e.tilt_x} - prev.tilt_x);
  if (mask & bit_tilt_y) w.zigzag(std::int64_t{e.tilt_y} - prev.tilt_y);
  if (mask & bit_key) w.zigzag(std::int64_t{e.key} - prev.key);
  if (mask & bit_time) w.zigzag(static_cast<std::int64_t>(e.time_us - prev.time_us));
}

template <class Int>
Int add_checked(ByteReader& r, Int base, std::int64_t delta, const char* field) {
  // A corrupt delta can be near the 64-bit limits: the sum itself must not overflow.
  std::int64_t value = 0;
  if (__builtin_add_overflow(static_cast<std::int64_t>(base), delta, &value) ||
      value < static_cast<std::int64_t>(std::numeric_limits<Int>::min()) ||
      value > static_cast<std::int64_t>(std::numeric_limits<Int>::max()))
    r.fail(std::string("event ") + field + " out of range");
  return static_cast<Int>(value);
}

InputEvent decode_event(ByteReader& r, const InputEvent& prev, std::uint32_t tick_end) {
  InputEvent e = prev;
  const std::uint8_t kind = r.u8();
  if (kind == 0 || kind >= static_cast<std::uint8_t>(EventKind::count_)) r.fail("unknown event kind " + std::to_string(kind));
  e.kind = static_cast<EventKind>(kind);
  const std::uint64_t tick = prev.tick + r.varint_at_most(max_chunk_ticks, "event tick step");
  if (tick >= tick_end) r.fail("event tick " + std::to_string(tick) + " is past the chunk's last tick");
  e.tick = static_cast<std::uint32_t>(tick);
  const std::uint64_t mask = r.varint_at_most(all_bits, "event field mask");
  if (mask & bit_pen_flags) e.pen_flags = r.u8();
  if (mask & bit_button) e.button = r.u8();
  if (mask & bit_mods) e.mods = r.u8();
  if (mask & bit_x) e.x = add_checked<std::int32_t>(r, prev.x, r.zigzag(), "x");
  if (mask & bit_y) e.y = add_checked<std::int32_t>(r, prev.y, r.zigzag(), "y");
  if (mask & bit_pressure) e.pressure = add_checked<std::uint16_t>(r, prev.pressure, r.zigzag(), "pressure");
  if (mask & bit_tilt_x) e.tilt_x = add_checked<std::int16_t>(r, prev.tilt_x, r.zigzag(), "tilt x");
  if (mask & bit_tilt_y) e.tilt_y = add_checked<std::int16_t>(r, prev.tilt_y, r.zigzag(), "tilt y");
  if (mask & bit_key) e.key = add_checked<std::int32_t>(r, prev.key, r.zigzag(), "key");
  if (mask & bit_time) e.time_us = prev.time_us + static_cast<std::uint64_t>(r.zigzag());
  if (e.button > 2) r.fail("event mouse button " + std::to_string(e.button) + " is not 0, 1 or 2");
  return e;
}

void write_frame_checksum(std::vector<std::uint8_t>& frame) {
  ByteWriter(frame).u64(checksum(frame));
}

// Checks the frame [0, body_end) against the u64 checksum that follows it.
void verify_checksum(std::span<const std::uint8_t> bytes, std::size_t body_end, std::uint64_t file_offset, const char* what) {
  ByteReader r(bytes.subspan(body_end), file_offset + body_end);
  const std::uint64_t stored = r.u64();
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
  // Fuzz builds only: mutated inputs must reach the decoder behind the checksum.
  (void)stored;
  (void)what;
#else
  if (stored != checksum(bytes.first(body_end))) throw DecodeError(file_offset, std::string(what) + " checksum mismatch");
#endif
}

}  // namespace

std::vector<std::uint8_t> encode_header(const JournalHeader& h) {
  std::vector<std::uint8_t> payload;
  ByteWriter p(payload);
  p.u16(h.version);
  p.u16(h.tick_rate);
  p.text(h.mode);
  p.text(h.engine_version);
  p.text(h.build);
  p.text(h.scene);
  p.u64(h.scene_hash);
  p.u64(h.seed);
  p.text(h.source);
  std::vector<std::uint8_t> frame(file_magic.begin(), file_magic.end());
  ByteWriter w(frame);
  w.u32(static_cast<std::uint32_t>(payload.size()));
  frame.insert(frame.end(), payload.begin(), payload.end());
  write_frame_checksum(frame);
  return frame;
}

JournalHeader decode_header(std::span<const std::uint8_t> bytes, std::size_t& size) {
  for (std::size_t i = 0; i < file_magic.size(); ++i) {
    if (i == bytes.size()) throw DecodeError(i, i == 0 ? "the file is empty" : "file ends inside the header");
    if (bytes[i] != file_magic[i]) throw DecodeError(0, "not a sketchstage journal (bad magic)");
  }
  if (bytes.size() < 12) throw DecodeError(bytes.size(), "file ends inside the header");
  ByteReader frame(bytes.subspan(8), 8);
  const std::uint32_t payload_size = frame.u32();
  if (payload_size > 8 * max_text_length + 64) throw DecodeError(8, "header size " + std::to_string(payload_size) + " is implausible");
  const std::size_t body_end = 12 + std::size_t{payload_size};
  if (bytes.size() < body_end + 8) throw DecodeError(bytes.size(), "file ends inside the header");
  ByteReader r(bytes.subspan(12, payload_size), 12);
  JournalHeader h;
  // The version before the checksum: a later format may checksum its header another way, and a
  // person needs to hear that the file is newer, not that it is damaged.
  h.version = r.u16();
  if (h.version != format_version)
    throw DecodeError(12, "format version " + std::to_string(h.version) + " is not supported (this build reads " +
                              std::to_string(format_version) + ")");
  verify_checksum(bytes, body_end, 0, "header");
  h.tick_rate = r.u16();
  if (h.tick_rate == 0 || h.tick_rate > 1000) throw DecodeError(14, "tick rate " + std::to_string(h.tick_rate) + " is implausible");
  h.mode = r.text(max_text_length);
  h.engine_version = r.text(max_text_length);
  h.build = r.text(max_text_length);
  h.scene = r.text(max_text_length);
  h.scene_hash = r.u64();
  h.seed = r.u64();
  h.source = r.text(max_text_length);
  size = body_end + 8;
  return h;
}

std::vector<std::uint8_t> encode_chunk(const Chunk& c) {
  std::vector<std::uint8_t> payload;
  ByteWriter p(payload);
  p.varint(c.first_tick);
  p.varint(c.tick_count);
  p.varint(c.part_ids.size());
  for (const std::uint16_t id : c.part_ids) p.varint(id);
  p.varint(c.events.size());
  InputEvent prev;
  prev.tick = c.first_tick;
  for (const InputEvent& e : c.events) {
    encode_event(p, e, prev);
    prev = e;
  }
  for (std::uint32_t t = 0; t < c.tick_count; ++t) {
    p.u64(c.tick_hashes[t]);
    for (std::size_t i = 0; i < c.part_ids.size(); ++i) p.u16(c.part_fragments[t * c.part_ids.size() + i]);
  }
  std::vector<std::uint8_t> frame;
  frame.reserve(payload.size() + 16);
  ByteWriter w(frame);
  w.u32(chunk_magic);
  w.u32(static_cast<std::uint32_t>(payload.size()));
  frame.insert(frame.end(), payload.begin(), payload.end());
  write_frame_checksum(frame);
  return frame;
}

Chunk decode_chunk(std::span<const std::uint8_t> bytes, std::uint64_t file_offset, std::size_t& size) {
  ByteReader frame(bytes, file_offset);
  if (frame.u32() != chunk_magic) throw DecodeError(file_offset, "no chunk marker");
  const std::uint32_t payload_size = frame.u32();
  if (payload_size > max_chunk_payload) throw DecodeError(file_offset + 4, "chunk size " + std::to_string(payload_size) + " is implausible");
  const std::size_t body_end = 8 + std::size_t{payload_size};
  if (bytes.size() < body_end + 8) throw DecodeError(file_offset, "file ends inside a chunk (torn write)");
  verify_checksum(bytes, body_end, file_offset, "chunk");

  ByteReader r(bytes.subspan(8, payload_size), file_offset + 8);
  Chunk c;
  c.first_tick = static_cast<std::uint32_t>(r.varint_at_most(0xFFFFFFFFu - max_chunk_ticks, "first tick"));
  c.tick_count = static_cast<std::uint32_t>(r.varint_at_most(max_chunk_ticks, "tick count"));
  if (c.tick_count == 0) r.fail("chunk with no ticks");
  const std::size_t part_count = r.varint_at_most(max_parts, "part count");
  for (std::size_t i = 0; i < part_count; ++i) {
    c.part_ids.push_back(static_cast<std::uint16_t>(r.varint_at_most(0xFFFF, "part id")));
    if (i > 0 && c.part_ids[i] <= c.part_ids[i - 1]) r.fail("part ids are not ascending");
  }
  const std::size_t event_count = r.varint_at_most(r.remaining() / 3, "event count");
  c.events.reserve(event_count);
  InputEvent prev;
  prev.tick = c.first_tick;
  const std::uint32_t tick_end = c.first_tick + c.tick_count;
  for (std::size_t i = 0; i < event_count; ++i) {
    prev = decode_event(r, prev, tick_end);
    c.events.push_back(prev);
  }
  const std::size_t per_tick = 8 + 2 * part_count;
  if (r.remaining() != per_tick * c.tick_count) r.fail("tick hash table has the wrong size");
  c.tick_hashes.reserve(c.tick_count);
  c.part_fragments.reserve(c.tick_count * part_count);
  for (std::uint32_t t = 0; t < c.tick_count; ++t) {
    c.tick_hashes.push_back(r.u64());
    for (std::size_t i = 0; i < part_count; ++i) c.part_fragments.push_back(r.u16());
  }
  size = body_end + 8;
  return c;
}

}  // namespace sks::journal
