// Content hash of a vehicle's parameters, written by `moto design` into every gains file
// (key "vehicle_hash": plain gains, gain schedule, augmented gains) and checked by `moto estimate`
// against the vehicle file it is given (README, "Offline estimation"; docs/observer.md, "Gain file").
//
// Canonical text: one line `key = value\n` per numeric field of VehicleParams, in declaration
// order, keys spelled as the C++ member path (`rear_body.mass`, `front_wheel.body.I_Bcm_B(0,1)`,
// `front_wheel.mfmc.pkx1`), values printed with printf "%.17g" (every double distinct in text;
// -0 prints as "-0"). `name` and `source_file` are NOT content: a renamed copy of the same
// machine hashes the same (the name is compared separately and only warned about), and a file
// moved to another path is the same vehicle. Nor are `realistic_file` (the realistic plant's
// companion data, which no gain is designed on) and the loader's `load_warnings`.
//
// Hash: CRC-64/XZ (ECMA-182 polynomial 0x42F0E1EBA9EA3693, reflected, init and xorout all ones;
// check value 0x995DC9BBDF1939FA for "123456789") of the canonical text, by Boost.CRC
// (boost/crc.hpp, header-only, from the Debian package libboost-dev the project already needs).
// It is a checksum against mistakes (a gain designed on a 400 kg rear body used with the 200 kg
// one), not a security measure: anybody can write a matching hash into a file by hand. A CRC is
// made for exactly that (every change of up to 3 bits and every burst of up to 64 bits is
// detected; otherwise two texts collide with probability 2^-64); a cryptographic hash (OpenSSL,
// nettle) would add a link dependency for a property this check does not need.
#pragma once

#include <cstdint>
#include <string>

#include "moto/estimator/vehicle_params.hpp"

namespace moto::io {

/// The canonical text of the header (one line per numeric field).
std::string vehicle_canonical_text(const VehicleParams& p);
/// CRC-64/XZ of arbitrary bytes (the header's parameters).
std::uint64_t crc64_xz(const std::string& bytes);
/// "crc64-xz:" and 16 lower-case hex digits of crc64_xz(vehicle_canonical_text(p)).
std::string vehicle_hash(const VehicleParams& p);

}  // namespace moto::io
