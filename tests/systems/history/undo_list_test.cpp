#include "systems/history/undo_list.hpp"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace sks::systems {
namespace {

struct Dropped {
  std::vector<std::pair<int, bool>> seen;  // entry, was done
  void operator()(int entry, bool was_done) { seen.emplace_back(entry, was_done); }
};

TEST(UndoList, UndoAndRedoMoveOneIndex) {
  std::vector<int> entries;
  std::uint32_t applied = 0;
  UndoList<int> list(entries, applied);
  Dropped dropped;
  list.push(1, 10, std::ref(dropped));
  list.push(2, 10, std::ref(dropped));
  ASSERT_EQ(applied, 2u);
  EXPECT_EQ(*list.undo(), 2);
  EXPECT_EQ(*list.undo(), 1);
  EXPECT_EQ(list.undo(), nullptr) << "nothing left to undo";
  EXPECT_EQ(*list.redo(), 1);
  EXPECT_EQ(applied, 1u);
  EXPECT_TRUE(dropped.seen.empty());
}

TEST(UndoList, ANewEntryDropsWhatWasUndone) {
  std::vector<int> entries;
  std::uint32_t applied = 0;
  UndoList<int> list(entries, applied);
  Dropped dropped;
  for (int i = 1; i <= 3; ++i) list.push(i, 10, std::ref(dropped));
  list.undo();
  list.undo();
  list.push(4, 10, std::ref(dropped));
  EXPECT_EQ(entries, (std::vector<int>{1, 4}));
  EXPECT_EQ(dropped.seen, (std::vector<std::pair<int, bool>>{{2, false}, {3, false}}));
  EXPECT_EQ(list.redo(), nullptr) << "the undone entries can no longer be redone";
}

TEST(UndoList, PastTheMostTheOldestGoes) {
  std::vector<int> entries;
  std::uint32_t applied = 0;
  UndoList<int> list(entries, applied);
  Dropped dropped;
  for (int i = 1; i <= 4; ++i) list.push(i, 3, std::ref(dropped));
  EXPECT_EQ(entries, (std::vector<int>{2, 3, 4}));
  EXPECT_EQ(applied, 3u);
  EXPECT_EQ(dropped.seen, (std::vector<std::pair<int, bool>>{{1, true}}));
}

}  // namespace
}  // namespace sks::systems
