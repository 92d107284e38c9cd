// Calibration record in EEPROM (see calibration_store.h).
#include "calibration_store.h"

#include <avr/eeprom.h>
#include <avr/io.h>

namespace {

const uint8_t kMagic0 = 'M';
const uint8_t kMagic1 = 'G';
const uint8_t kVersion = 1;

uint8_t crc8(uint8_t crc, uint8_t byte)
{
    crc ^= byte;
    for (uint8_t i = 0; i < 8; ++i) crc = (uint8_t)((crc & 0x80) ? (crc << 1) ^ 0x07 : crc << 1);
    return crc;
}

bool fits(uint16_t address)
{
    return (uint32_t)address + CALIBRATION_RECORD_BYTES <= (uint32_t)E2END + 1;
}

uint8_t *at(uint16_t address) { return (uint8_t *)(uintptr_t)address; }

}  // namespace

StoreStatus saveCalibration(const Mpu6050Calibration &cal, uint16_t address)
{
    if (!fits(address)) return StoreStatus::BadAddress;
    uint8_t record[CALIBRATION_RECORD_BYTES];
    record[0] = kMagic0;
    record[1] = kMagic1;
    record[2] = kVersion;
    const uint8_t *src = (const uint8_t *)&cal;
    for (uint8_t i = 0; i < (uint8_t)sizeof cal; ++i) record[3 + i] = src[i];
    uint8_t crc = 0;
    for (uint8_t i = 0; i < (uint8_t)(CALIBRATION_RECORD_BYTES - 1); ++i) crc = crc8(crc, record[i]);
    record[CALIBRATION_RECORD_BYTES - 1] = crc;
    eeprom_update_block(record, at(address), CALIBRATION_RECORD_BYTES);
    return StoreStatus::Ok;
}

StoreStatus loadCalibration(Mpu6050Calibration &cal, uint16_t address)
{
    if (!fits(address)) return StoreStatus::BadAddress;
    uint8_t record[CALIBRATION_RECORD_BYTES];
    eeprom_read_block(record, at(address), CALIBRATION_RECORD_BYTES);
    if (record[0] != kMagic0 || record[1] != kMagic1) return StoreStatus::Empty;
    if (record[2] != kVersion) return StoreStatus::BadVersion;
    uint8_t crc = 0;
    for (uint8_t i = 0; i < (uint8_t)(CALIBRATION_RECORD_BYTES - 1); ++i) crc = crc8(crc, record[i]);
    if (crc != record[CALIBRATION_RECORD_BYTES - 1]) return StoreStatus::BadChecksum;
    uint8_t *dst = (uint8_t *)&cal;
    for (uint8_t i = 0; i < (uint8_t)sizeof cal; ++i) dst[i] = record[3 + i];
    return StoreStatus::Ok;
}
