// Internal to lc_reference: splitting an image's rows over threads, and the
// float-to-RGBA8 conversion every image output shares.
#pragma once

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include <glm/glm.hpp>

namespace lc_ref::detail {

// Calls row_function(r) once for every r in [0, rows), on all hardware threads.
// Each row writes only its own pixels, so the result is the same whatever the
// schedule. The first exception a row throws is rethrown here after the join.
template <typename RowFunction>
void for_each_row(uint32_t rows, const RowFunction& row_function) {
    const uint32_t thread_count = std::max(1u, std::min(std::thread::hardware_concurrency(), rows));
    std::atomic<uint32_t> next_row{0};
    std::exception_ptr first_error;
    std::mutex error_mutex;
    auto worker = [&] {
        for (uint32_t r = next_row++; r < rows; r = next_row++) {
            try {
                row_function(r);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(error_mutex);
                if (!first_error) first_error = std::current_exception();
                next_row = rows;  // no point finishing an image that will not be returned
            }
        }
    };
    std::vector<std::thread> threads;
    for (uint32_t i = 1; i < thread_count; ++i) threads.emplace_back(worker);
    worker();
    for (std::thread& t : threads) t.join();
    if (first_error) std::rethrow_exception(first_error);
}

// round(clamp(v, 0, 1) * 255), as a UNORM8 render target stores it.
inline uint8_t to_unorm8(float v) { return uint8_t(std::lround(glm::clamp(v, 0.0f, 1.0f) * 255.0f)); }

}  // namespace lc_ref::detail
