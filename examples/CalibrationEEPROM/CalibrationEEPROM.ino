// CalibrationEEPROM: calibrate once at rest, keep the result in EEPROM, and
// start from it on every later boot (no need to hold the sensor still then).
//
// First boot (EEPROM blank): "stored=Empty", begin() calibrates at rest
// (keep the sensor still and flat, Z up, for about a second), the result is
// saved ("save=Ok"), read back into the running pipeline ("load=Ok") and
// compared with what was saved ("match=1").
// Next boots: "stored=Ok", begin() uses the record (useStoredCalibration).
// A damaged record reads as BadChecksum and a record of another format as
// BadVersion: both are reported, and a fresh calibration replaces them.
// Send 'c' (Serial Monitor, 115200 baud) to calibrate again and save.
//
// Printed calibration, in raw counts at the ranges it was taken at
// (+-2 g: 16384 counts per g; +-250 deg/s: 131 counts per deg/s):
//   gyro_bias=157,-92,52 accel_offset=328,-492,819 samples=512
#include <MPU6050Gravity.h>

MPU6050Gravity imu;

// Where the 18-byte record lives in the AVR's EEPROM (0..1006 on the UNO).
static const uint16_t EEPROM_ADDRESS = 0;

static const __FlashStringHelper *storeName(StoreStatus s)
{
    switch (s) {
    case StoreStatus::Ok: return F("Ok");
    case StoreStatus::Empty: return F("Empty");
    case StoreStatus::BadVersion: return F("BadVersion");
    case StoreStatus::BadChecksum: return F("BadChecksum");
    case StoreStatus::BadAddress: return F("BadAddress");
    }
    return F("Unknown");
}

static void printCalibration(const char *label, const Mpu6050Calibration &c)
{
    Serial.print(label);
    Serial.print(F(" gyro_bias="));
    for (uint8_t i = 0; i < 3; ++i) {
        Serial.print(c.gyroBias[i]);
        Serial.print(i < 2 ? ',' : ' ');
    }
    Serial.print(F("accel_offset="));
    for (uint8_t i = 0; i < 3; ++i) {
        Serial.print(c.accelOffset[i]);
        Serial.print(i < 2 ? ',' : ' ');
    }
    Serial.print(F("samples="));
    Serial.println(c.samples);
}

static bool sameCalibration(const Mpu6050Calibration &a, const Mpu6050Calibration &b)
{
    for (uint8_t i = 0; i < 3; ++i) {
        if (a.gyroBias[i] != b.gyroBias[i] || a.accelOffset[i] != b.accelOffset[i]) return false;
    }
    return a.samples == b.samples && a.accelRange == b.accelRange && a.gyroRange == b.gyroRange;
}

// begin() until it succeeds, calibrating at rest unless useStored.
static void startPipeline(bool useStored)
{
    PipelineConfig cfg;
    cfg.useStoredCalibration = useStored;
    cfg.eepromAddress = EEPROM_ADDRESS;
    MpuStatus st;
    while ((st = imu.begin(cfg)) != MpuStatus::Ok) {
        Serial.print(F("begin failed: "));
        Serial.println((const __FlashStringHelper *)mpuStatusName(st));
        delay(1000);
    }
}

// Save the calibration in use, then load it back into the pipeline and check
// that what came back is what went in.
static void saveAndVerify()
{
    const Mpu6050Calibration saved = imu.calibration();
    Serial.print(F("save="));
    Serial.println(storeName(imu.saveCalibration(EEPROM_ADDRESS)));
    printCalibration("saved", saved);
    const StoreStatus ls = imu.loadCalibration(EEPROM_ADDRESS);
    Serial.print(F("load="));
    Serial.println(storeName(ls));
    printCalibration("loaded", imu.calibration());
    Serial.print(F("match="));
    Serial.println(ls == StoreStatus::Ok && sameCalibration(saved, imu.calibration()) ? 1 : 0);
}

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    Mpu6050Calibration stored;
    const StoreStatus ss = loadCalibration(stored, EEPROM_ADDRESS);
    Serial.print(F("stored="));
    Serial.println(storeName(ss));
    startPipeline(ss == StoreStatus::Ok);
    if (ss == StoreStatus::Ok) {
        printCalibration("using", imu.calibration());
    } else {
        saveAndVerify();
    }
}

void loop()
{
    imu.update();
    if (Serial.available() > 0 && Serial.read() == 'c') {
        Serial.println(F("calibrating: keep the sensor still"));
        startPipeline(false);
        saveAndVerify();
    }
}
