// The MPU-6050 calibration in the AVR's EEPROM, so it survives a reboot.
//
// Record layout at the given EEPROM address (18 bytes):
//   'M' 'G'  magic
//   1        format version
//   15 bytes Mpu6050Calibration, little-endian as the AVR stores it
//   CRC-8    (polynomial 0x07, initial 0x00) over the 17 bytes before it
// A blank EEPROM (0xFF everywhere) has no magic and reads back as Empty, not
// as a calibration of 0xFFFF counts.
#ifndef MPU6050GRAVITY_CALIBRATION_STORE_H
#define MPU6050GRAVITY_CALIBRATION_STORE_H

#include <stdint.h>
#include "mpu6050.h"

enum class StoreStatus : uint8_t {
    Ok = 0,
    Empty,         // no record at that address (no magic): nothing stored yet
    BadVersion,    // a record of another format version
    BadChecksum,   // the record is damaged (CRC mismatch)
    BadAddress     // the record would not fit in the EEPROM
};

// Bytes one record takes.
static const uint16_t CALIBRATION_RECORD_BYTES = 3 + sizeof(Mpu6050Calibration) + 1;

// Write the calibration at `address` (0..E2END - 17). Only bytes that
// change are written (eeprom_update_*: saves EEPROM wear). Ok or BadAddress.
// Blocking: about 3.4 ms per byte that changes (EEPROM write time).
StoreStatus saveCalibration(const Mpu6050Calibration &cal, uint16_t address = 0);

// Read it back. Ok (cal filled), or Empty / BadVersion / BadChecksum /
// BadAddress with cal untouched.
StoreStatus loadCalibration(Mpu6050Calibration &cal, uint16_t address = 0);

#endif
