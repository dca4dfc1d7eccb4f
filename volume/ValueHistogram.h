#pragma once
// How a volume's values are spread: counts in equal bins over [lo, hi] and the percentiles read
// from them (each to a bin's width), for `volt info` and for transfer-function ranges given as
// percentiles (render/SceneKinds.h).
//
//   volt::ValueHistogram h(lo, hi);
//   h.add(value);                      // or add(value, voxels) for a tile
//   double median = h.percentile(50);

#include <openvdb/Types.h>

#include <vector>

namespace volt {

class ValueHistogram {
public:
    static constexpr int kBins = 4096;
    ValueHistogram() = default;
    ValueHistogram(double lo, double hi) : lo_(lo), width_((hi - lo) / kBins), counts_(kBins, 0) {}

    void add(double value, openvdb::Index64 count = 1) {
        const int b = width_ > 0.0 ? int((value - lo_) / width_) : 0;
        counts_[std::size_t(b < 0 ? 0 : b >= kBins ? kBins - 1 : b)] += count;
        total_ += count;
    }
    void merge(const ValueHistogram& other) {
        for (int b = 0; b < kBins; ++b) counts_[std::size_t(b)] += other.counts_[std::size_t(b)];
        total_ += other.total_;
    }
    /// The value below which `percent` of the values lie: the center of the bin that reaches it.
    double percentile(double percent) const {
        double below = 0.0;
        int b = 0;
        while (b < kBins - 1 && below + double(counts_[std::size_t(b)]) < percent / 100.0 * double(total_))
            below += double(counts_[std::size_t(b++)]);
        return lo_ + (b + 0.5) * width_;
    }
    /// The counts regrouped into `bins` equal bins (bins divides kBins or not: each of the
    /// fine bins goes to the coarse bin that holds its start).
    std::vector<openvdb::Index64> coarse(int bins) const {
        std::vector<openvdb::Index64> out(std::size_t(bins), 0);
        for (int b = 0; b < kBins; ++b) out[std::size_t(b * bins / kBins)] += counts_[std::size_t(b)];
        return out;
    }

private:
    double lo_ = 0.0, width_ = 0.0;
    std::vector<openvdb::Index64> counts_ = std::vector<openvdb::Index64>(kBins, 0);
    openvdb::Index64 total_ = 0;
};

}  // namespace volt
