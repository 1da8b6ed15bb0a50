#pragma once
// Face of systems/history (tests/house_rules_test.cpp lists it): other capabilities may include it.
// The one undo mechanism (the drawing's edits, the studio's operations, the presentation's
// operators): entries in order, the first `applied` of them done and the rest undone, so undo and
// redo move one index and a new entry drops what was undone. A component keeps the list and the
// index as fields of its own (EditHistory, SkeletonHistory; PresentationMode counts the undone
// from the end, as its journals have it); an UndoList works on them.

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace sks::systems {

template <class Entry>
class UndoList {
 public:
  UndoList(std::vector<Entry>& entries, std::uint32_t& applied) : entries_(entries), applied_(applied) {}

  // Drops the undone entries, appends `entry`, and past `most` entries drops the oldest; each
  // dropped entry goes to `dropped(entry, was_done)` first, to let go of what only it kept.
  template <class Dropped>
  void push(Entry entry, std::size_t most, Dropped&& dropped) {
    for (std::size_t i = applied_; i < entries_.size(); ++i) dropped(entries_[i], false);
    entries_.resize(applied_);
    entries_.push_back(std::move(entry));
    if (entries_.size() > most) {
      dropped(entries_.front(), true);
      entries_.erase(entries_.begin());
    }
    applied_ = static_cast<std::uint32_t>(entries_.size());
  }

  // The entry undo takes back, counted undone from now; nullptr when nothing is done.
  Entry* undo() { return applied_ == 0 ? nullptr : &entries_[--applied_]; }
  // The entry redo does again, counted done from now; nullptr when nothing is undone.
  Entry* redo() { return applied_ >= entries_.size() ? nullptr : &entries_[applied_++]; }

 private:
  std::vector<Entry>& entries_;
  std::uint32_t& applied_;
};

}  // namespace sks::systems
