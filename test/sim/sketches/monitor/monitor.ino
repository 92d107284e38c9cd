// Bus and data monitor for the simulator bench, written from the MPU-6050
// register map on Arduino's Wire. Every 20 ms it prints one line:
//   t=<ms> p=<probe code> w=<WHO_AM_I> pw=<PWR_MGMT_1> wc=<code of a register
//   write> n=<bytes of a 14-byte burst> e=<INT edges in the period>
//   ax= ay= az= gz=
// and re-initialises the part when PWR_MGMT_1 reads 0x40 (it was reset).
// First it exercises the 24C02-style EEPROM at 0x50 on the same bus.
#include <Wire.h>

static const uint8_t ADDR = 0x68;
static volatile uint16_t edges;
static void onInt() { edges++; }

static uint8_t wr(uint8_t a, uint8_t reg, uint8_t v) {
  Wire.beginTransmission(a);
  Wire.write(reg);
  Wire.write(v);
  return Wire.endTransmission();
}

static uint8_t rd(uint8_t a, uint8_t reg, uint8_t *buf, uint8_t n) {
  Wire.beginTransmission(a);
  Wire.write(reg);
  if (Wire.endTransmission(false) != 0) { Wire.endTransmission(); return 0; }
  uint8_t got = Wire.requestFrom(a, n);
  for (uint8_t i = 0; i < got; i++) buf[i] = Wire.read();
  return got;
}

static uint8_t rd1(uint8_t a, uint8_t reg) {
  uint8_t v = 0xEE;
  if (rd(a, reg, &v, 1) != 1) return 0xEE;
  return v;
}

static int16_t be16(const uint8_t *b) { return (int16_t)((uint16_t)b[0] << 8 | b[1]); }

static void init6050() {
  wr(ADDR, 0x1A, 0x01);   // DLPF 1
  wr(ADDR, 0x19, 0x00);   // 1 kHz
  wr(ADDR, 0x1C, 0x00);   // +-2 g
  wr(ADDR, 0x1B, 0x00);   // +-250 deg/s
  wr(ADDR, 0x38, 0x01);   // DATA_RDY_EN
  wr(ADDR, 0x6B, 0x01);   // wake, PLL
}

void setup() {
  Serial.begin(1000000);
  Wire.begin();
  Wire.setClock(400000);
  pinMode(2, INPUT);
  attachInterrupt(digitalPinToInterrupt(2), onInt, RISING);

  // EEPROM at 0x50: erased byte, write, read back; the MPU-6050 unaffected.
  uint8_t p50 = 0;
  Wire.beginTransmission(0x50);
  p50 = Wire.endTransmission();
  uint8_t before = rd1(0x50, 0x10);
  uint8_t wc = wr(0x50, 0x10, 0x5A);
  uint8_t after = rd1(0x50, 0x10);
  uint8_t nxt = rd1(0x50, 0x11);
  uint8_t who = rd1(ADDR, 0x75);
  uint8_t smp = rd1(ADDR, 0x19);
  Serial.print(F("ee p=")); Serial.print(p50);
  Serial.print(F(" before=")); Serial.print(before);
  Serial.print(F(" wc=")); Serial.print(wc);
  Serial.print(F(" after=")); Serial.print(after);
  Serial.print(F(" next=")); Serial.print(nxt);
  Serial.print(F(" who=")); Serial.print(who);
  Serial.print(F(" smplrt=")); Serial.println(smp);
  init6050();
}

void loop() {
  static uint32_t next = 20;
  while (millis() < next) {}
  next += 20;
  noInterrupts(); uint16_t e = edges; edges = 0; interrupts();
  Wire.beginTransmission(ADDR);
  uint8_t p = Wire.endTransmission();
  uint8_t w = rd1(ADDR, 0x75);
  uint8_t pw = rd1(ADDR, 0x6B);
  uint8_t wc = wr(ADDR, 0x19, 0x00);
  uint8_t b[14] = {0};
  uint8_t n = rd(ADDR, 0x3B, b, 14);
  Serial.print(F("t=")); Serial.print(millis());
  Serial.print(F(" p=")); Serial.print(p);
  Serial.print(F(" w=")); Serial.print(w);
  Serial.print(F(" pw=")); Serial.print(pw);
  Serial.print(F(" wc=")); Serial.print(wc);
  Serial.print(F(" n=")); Serial.print(n);
  Serial.print(F(" e=")); Serial.print(e);
  Serial.print(F(" ax=")); Serial.print(be16(b));
  Serial.print(F(" ay=")); Serial.print(be16(b + 2));
  Serial.print(F(" az=")); Serial.print(be16(b + 4));
  Serial.print(F(" gz=")); Serial.println(be16(b + 12));
  if (pw == 0x40) {
    init6050();
    Serial.println(F("reinit"));
  }
}
