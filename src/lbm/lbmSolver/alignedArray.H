/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::alignedArray

Description
    A flat, 64-byte aligned array of trivially copyable values for the hot
    loops (OpenFOAM's List gives no alignment guarantee). Pages are first
    touched by the OpenMP threads, in the static schedule of the kernels.

\*---------------------------------------------------------------------------*/

#ifndef alignedArray_H
#define alignedArray_H

#include <cstdlib>
#include <cstddef>
#include <new>
#include <cstring>

namespace Foam
{
namespace lbm
{

template<class T>
class alignedArray
{
    T* data_;
    std::size_t size_;

public:

    static constexpr std::size_t alignment = 64;

    alignedArray()
    :
        data_(nullptr),
        size_(0)
    {}

    explicit alignedArray(const std::size_t n)
    :
        alignedArray()
    {
        resize(n);
    }

    alignedArray(const alignedArray&) = delete;
    alignedArray& operator=(const alignedArray&) = delete;

    ~alignedArray()
    {
        std::free(data_);
    }

    //- Resize, discarding the contents; zero-filled by the threads
    void resize(const std::size_t n)
    {
        std::free(data_);
        data_ = nullptr;
        size_ = n;
        if (n == 0)
        {
            return;
        }
        const std::size_t bytes =
            ((n*sizeof(T) + alignment - 1)/alignment)*alignment;
        data_ = static_cast<T*>(std::aligned_alloc(alignment, bytes));
        if (!data_)
        {
            throw std::bad_alloc();
        }

        const std::ptrdiff_t len = std::ptrdiff_t(n);
        #pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < len; ++i)
        {
            data_[i] = T(0);
        }
    }

    //- Copy the contents of another array of the same size
    void copy(const alignedArray& a)
    {
        if (a.size_ != size_)
        {
            resize(a.size_);
        }
        const std::ptrdiff_t len = std::ptrdiff_t(size_);
        T* __restrict__ d = data_;
        const T* __restrict__ s = a.data_;
        #pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < len; ++i)
        {
            d[i] = s[i];
        }
    }

    std::size_t size() const { return size_; }
    T* data() { return data_; }
    const T* data() const { return data_; }
    T& operator[](const std::size_t i) { return data_[i]; }
    const T& operator[](const std::size_t i) const { return data_[i]; }
};

} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
