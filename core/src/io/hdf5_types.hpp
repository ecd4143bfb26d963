#pragma once
// C++ type → HDF5 native type, for the io/ writers and readers (private to core/).
#include <hdf5.h>

#include <cstdint>

namespace sph::h5 {

template <class T>
hid_t native();
template <>
inline hid_t native<double>() { return H5T_NATIVE_DOUBLE; }
template <>
inline hid_t native<float>() { return H5T_NATIVE_FLOAT; }
template <>
inline hid_t native<std::int32_t>() { return H5T_NATIVE_INT32; }
template <>
inline hid_t native<std::uint32_t>() { return H5T_NATIVE_UINT32; }
template <>
inline hid_t native<std::uint8_t>() { return H5T_NATIVE_UINT8; }

}  // namespace sph::h5
