// The integrity trailer's pieces open.cpp needs besides iq_check_trailer (isoquad.h).
#pragma once
#include <stddef.h>
#include <stdint.h>

#include "isoquad.h"

// Returns true when the `size` bytes end with the trailer's marker (the CRC is not checked).
bool iq_has_trailer(const uint8_t* data, size_t size);

// Returns IQ_ERR_CHECKSUM with the message for bytes that have no trailer.
iq_status iq_fail_no_trailer(iq_error* err);

// The table-driven CRC-32C that iq_crc32c uses where the CPU has no CRC instruction; declared
// so tests can check it on x86-64 too (same convention as iq_crc32c).
uint32_t iq_crc32c_portable(uint32_t crc, const void* data, size_t size);
