#pragma once
// Private to the engine core: the per-contact history that the rolling and cohesion laws keep
// beyond the tangential spring, in one store sized from the registry rows of the laws in use
// (LawEntry::history_doubles), as LAMMPS's granular model sizes its history in init().
//
// Every contact (a neighbour-list entry, or a wall slot) owns `width()` blocks of 3 doubles;
// each law slot owns a fixed range of them (HistoryLayout). The engine moves, clears, carries
// over and saves whole rows and never looks inside: a law with history needs no engine code.
// Convention, as for the tangential spring: a pair's history is seen from the particle of the
// lower index at the last build, and seen from the other particle every double is negated (the
// history of a law is vectors in the contact frame).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "auger/dem/contact/material.hpp"
#include "auger/dem/core/vec3.hpp"

namespace auger::dem::engine {

/// Where each law slot's history lies in a row, in blocks of 3 doubles.
struct HistoryLayout {
  std::uint32_t rolling = 0;         ///< first block of the rolling law's history
  std::uint32_t rolling_blocks = 0;  ///< blocks of the rolling law (0: none in use keeps any)
  std::uint32_t cohesion = 0;        ///< first block of the cohesion law's history
  std::uint32_t cohesion_blocks = 0;
  std::uint32_t width = 0;  ///< blocks per contact; 0: no law in use keeps extra history

  /// The layout for the pairs that can meet: each slot gets the largest history of the laws
  /// chosen for it (PairCoefficients::history_doubles, from the registry), rounded up to whole
  /// blocks. Throws std::runtime_error when a contact law keeps more than the engine's
  /// tangential spring (3 doubles).
  static HistoryLayout for_pairs(const std::vector<const PairCoefficients*>& used);
};

/// The extra history of a set of contacts: `width` blocks (Vec3) per contact, contiguous.
class HistoryStore {
 public:
  void set_width(std::size_t width) { width_ = width; data_.clear(); }
  std::size_t width() const { return width_; }
  /// Contacts held.
  std::size_t size() const { return width_ ? data_.size() / width_ : 0; }
  bool empty() const { return data_.empty(); }
  /// `contacts` contacts, all history cleared.
  void assign(std::size_t contacts) { data_.assign(contacts * width_, Vec3{}); }
  /// Keeps the first `contacts` rows; new rows are cleared.
  void resize(std::size_t contacts) { data_.resize(contacts * width_, Vec3{}); }
  Vec3* row(std::size_t k) { return data_.data() + k * width_; }
  const Vec3* row(std::size_t k) const { return data_.data() + k * width_; }
  void clear_row(std::size_t k) {
    for (std::size_t q = 0; q < width_; ++q) data_[k * width_ + q] = Vec3{};
  }
  /// Row `to` of this store := row `from` of `src` (the same width), negated when `flip`.
  void copy_row(std::size_t to, const HistoryStore& src, std::size_t from, bool flip) {
    for (std::size_t q = 0; q < width_; ++q) {
      const Vec3 h = src.data_[from * width_ + q];
      data_[to * width_ + q] = flip ? -h : h;
    }
  }
  /// Row `to` := row `from`, within this store (to <= from when compacting).
  void move_row(std::size_t to, std::size_t from) {
    for (std::size_t q = 0; q < width_; ++q) data_[to * width_ + q] = data_[from * width_ + q];
  }
  void swap(HistoryStore& o) {
    data_.swap(o.data_);
    std::swap(width_, o.width_);
  }
  /// The blocks, row by row (for checkpoints).
  std::vector<Vec3>& blocks() { return data_; }
  const std::vector<Vec3>& blocks() const { return data_; }
  std::size_t capacity_bytes() const { return data_.capacity() * sizeof(Vec3); }

 private:
  std::size_t width_ = 0;
  std::vector<Vec3> data_;
};

}  // namespace auger::dem::engine
