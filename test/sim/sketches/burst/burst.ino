// Streaming reader for the simulator bench, written from the MPU-6050
// register map on Arduino's Wire. Configures +-8 g, +-500 deg/s, DLPF 1,
// 1 kHz, data-ready interrupt on pin 2 (configuration first, wake last).
// Phase 1: 300 back-to-back 14-byte burst reads of 0x3B, each printed as
//   "b <28 hex digits>" (accel, temp, gyro, big-endian).
// Phase 2: one burst per data-ready interrupt, sleeping (idle) between,
//   until the simulator's time limit; prints "s <second> n=<reads>" once a
//   second. This is the 1 kHz load used for the speed measurement.
#include <Wire.h>
#include <avr/sleep.h>

static const uint8_t ADDR = 0x68;
static volatile bool ready;
static uint8_t buf[14];
static uint32_t reads;

static void onInt() { ready = true; }

static void wr(uint8_t reg, uint8_t v) {
  Wire.beginTransmission(ADDR);
  Wire.write(reg);
  Wire.write(v);
  Wire.endTransmission();
}

static uint8_t burst() {
  Wire.beginTransmission(ADDR);
  Wire.write(0x3B);
  if (Wire.endTransmission(false) != 0) return 0;
  uint8_t n = Wire.requestFrom(ADDR, (uint8_t)14);
  for (uint8_t i = 0; i < n; i++) buf[i] = Wire.read();
  return n;
}

static void hex2(uint8_t v) {
  static const char d[] = "0123456789abcdef";
  Serial.write(d[v >> 4]);
  Serial.write(d[v & 15]);
}

void setup() {
  Serial.begin(1000000);
  Wire.begin();
  Wire.setClock(400000);
  pinMode(2, INPUT);
  wr(0x1A, 0x01);   // CONFIG: DLPF_CFG 1 -> 1 kHz gyro output rate
  wr(0x19, 0x00);   // SMPLRT_DIV 0 -> 1 kHz sample rate
  wr(0x1C, 0x10);   // ACCEL_CONFIG: AFS_SEL 2, +-8 g
  wr(0x1B, 0x08);   // GYRO_CONFIG: FS_SEL 1, +-500 deg/s
  wr(0x38, 0x01);   // INT_ENABLE: DATA_RDY_EN
  wr(0x6B, 0x01);   // PWR_MGMT_1: wake, PLL with X gyro
  delay(5);
  for (uint16_t k = 0; k < 300; k++) {
    uint8_t n = burst();
    Serial.write('b');
    Serial.write(' ');
    for (uint8_t i = 0; i < n; i++) hex2(buf[i]);
    Serial.write('\n');
  }
  Serial.println(F("phase2"));
  attachInterrupt(digitalPinToInterrupt(2), onInt, RISING);
  set_sleep_mode(SLEEP_MODE_IDLE);
}

void loop() {
  noInterrupts();
  if (!ready) {
    sleep_enable();
    interrupts();
    sleep_cpu();
    sleep_disable();
    return;
  }
  ready = false;
  interrupts();
  if (burst() == 14) reads++;
  static uint32_t nextSecond = 1;
  if (millis() >= nextSecond * 1000UL) {
    Serial.print(F("s ")); Serial.print(nextSecond);
    Serial.print(F(" n=")); Serial.println(reads);
    nextSecond++;
  }
}
