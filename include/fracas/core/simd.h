#ifndef fracas_core_simd_h
#define fracas_core_simd_h

#include <cstddef>
#include <cstring>

namespace fracas::core::simd
{
  /**
   * A batch of cells' values, one per lane: GCC's vector extension, so that
   * the cell pass runs the same arithmetic on several cells at once in
   * whatever vector instructions the build targets (two doubles per SSE2
   * register on x86-64-v2). Debian's deal.II is built without
   * VectorizedArray's intrinsics (DEAL_II_VECTORIZATION_WIDTH_IN_BITS 0),
   * hence this. The lanes do exactly the scalar code's operations in its
   * order (no fused multiply-add on x86-64-v2): the results are bit for bit
   * the scalar loop's.
   */
  constexpr unsigned int width = 2;
  typedef double batch __attribute__((vector_size(width * sizeof(double))));

  /// Lanes of a value type: width for a batch, 1 for a double.
  template <typename T>
  constexpr unsigned int lanes = 1;
  template <>
  constexpr unsigned int lanes<batch> = width;

  /// p[0], p[stride], ... into the lanes (a double: p[0]).
  template <typename T>
  inline T
  load(const double *p, const std::size_t stride)
  {
    if constexpr (lanes<T> == 1)
      return *p;
    else
      {
        T x;
        for (unsigned int l = 0; l < lanes<T>; ++l)
          x[l] = p[l * stride];
        return x;
      }
  }

  /// The lanes of @p x into p[0], p[stride], ...
  template <typename T>
  inline void
  store(const T &x, double *p, const std::size_t stride)
  {
    if constexpr (lanes<T> == 1)
      *p = x;
    else
      for (unsigned int l = 0; l < lanes<T>; ++l)
        p[l * stride] = x[l];
  }

  /// n values per cell (n contiguous doubles per cell, cells contiguous)
  /// of the batch's cells, value-major: out[k] holds value k of each cell.
  template <typename T, unsigned int n>
  inline void
  load_cells(const double *p, T out[n])
  {
    for (unsigned int k = 0; k < n; ++k)
      out[k] = load<T>(p + k, n);
  }

  /// The inverse of load_cells().
  template <typename T, unsigned int n>
  inline void
  store_cells(const T in[n], double *p)
  {
    for (unsigned int k = 0; k < n; ++k)
      store(in[k], p + k, n);
  }

  /// A node's x and y (a force, a velocity) in one register.
  typedef double xy __attribute__((vector_size(2 * sizeof(double))));

  inline xy
  load_xy(const double *p)
  {
    xy x;
    std::memcpy(&x, p, sizeof(xy));
    return x;
  }

  inline void
  store_xy(const xy &x, double *p)
  {
    std::memcpy(p, &x, sizeof(xy));
  }
} // namespace fracas::core::simd

#endif
