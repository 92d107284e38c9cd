// Register-map probe for the simulator bench, written only from the
// MPU-6050 register map (RM-MPU-6000A-00) on Arduino's Wire, as a
// third-party driver would be. It walks through identity, sleep, every
// full-scale range, the sample-rate settings and the FIFO, and prints one
// "key=value" line per step at 1 Mbaud; test/sim/test_regmap.py checks the
// numbers against the datasheet and the scenario's physics.
#include <Wire.h>
#include <avr/sleep.h>

// On the Leonardo and Micro (ATmega32U4) Serial is the USB port, which the
// simulator does not model: there the sketch prints on Serial1 (USART1,
// what mpusim --mcu atmega32u4 prints), and the INT wire is on pin 7
// (pins 2 and 3 are SDA and SCL).
#ifdef __AVR_ATmega32U4__
#define Serial Serial1
static const uint8_t kIntPin = 7;
#else
static const uint8_t kIntPin = 2;
#endif

static uint8_t addr = 0x68;
static volatile uint16_t edges;

static void onInt() { edges++; }

static uint8_t wr(uint8_t reg, uint8_t v) {
  Wire.beginTransmission(addr);
  Wire.write(reg);
  Wire.write(v);
  return Wire.endTransmission();
}

static uint8_t rd(uint8_t reg, uint8_t *buf, uint8_t n) {
  Wire.beginTransmission(addr);
  Wire.write(reg);
  if (Wire.endTransmission(false) != 0) return 0;
  uint8_t got = Wire.requestFrom(addr, n);
  for (uint8_t i = 0; i < got; i++) buf[i] = Wire.read();
  return got;
}

static uint8_t rd1(uint8_t reg) {
  uint8_t v = 0xEE;
  rd(reg, &v, 1);
  return v;
}

static int16_t be16(const uint8_t *b) { return (int16_t)((uint16_t)b[0] << 8 | b[1]); }

static uint8_t probe(uint8_t a) {
  Wire.beginTransmission(a);
  return Wire.endTransmission();
}

// INT edges counted over `us` microseconds.
static uint16_t countEdges(uint32_t us) {
  noInterrupts(); edges = 0; interrupts();
  uint32_t t0 = micros();
  while (micros() - t0 < us) {}
  noInterrupts(); uint16_t n = edges; interrupts();
  return n;
}

static void printData(const char *tag, int k) {
  uint8_t b[14];
  uint8_t n = rd(0x3B, b, 14);
  Serial.print(tag); Serial.print(k);
  Serial.print(F(" n=")); Serial.print(n);
  static const char *const names[7] = {"ax", "ay", "az", "temp", "gx", "gy", "gz"};
  for (uint8_t i = 0; i < 7; i++) {
    Serial.print(' '); Serial.print(names[i]); Serial.print('='); Serial.print(be16(b + 2 * i));
  }
  Serial.println();
}

static uint16_t fifoCount() {
  uint8_t b[2] = {0, 0};
  rd(0x72, b, 2);
  return (uint16_t)b[0] << 8 | b[1];
}

void setup() {
  Serial.begin(1000000);
  Wire.begin();
  Wire.setClock(400000);
  pinMode(kIntPin, INPUT);
  attachInterrupt(digitalPinToInterrupt(kIntPin), onInt, RISING);

  uint8_t p68 = probe(0x68), p69 = probe(0x69);
  uint8_t b1;
  Serial.print(F("probe68=")); Serial.print(p68);
  Serial.print(F(" probe69=")); Serial.print(p69);
  addr = p68 == 0 ? 0x68 : 0x69;
  Serial.print(F(" read68=")); Serial.print(Wire.requestFrom((uint8_t)0x68, (uint8_t)1));
  while (Wire.available()) Wire.read();
  Serial.print(F(" read69=")); Serial.print(Wire.requestFrom((uint8_t)0x69, (uint8_t)1));
  while (Wire.available()) Wire.read();
  Serial.println();

  Serial.print(F("id who=")); Serial.print(rd1(0x75));
  Serial.print(F(" pwr=")); Serial.print(rd1(0x6B));
  Serial.print(F(" cfg=")); Serial.print(rd1(0x1A));
  Serial.print(F(" intcfg=")); Serial.print(rd1(0x37));
  // Read-only: a write to WHO_AM_I and to a data register changes nothing.
  wr(0x75, 0x12);
  wr(0x3B, 0x55);
  Serial.print(F(" who_after_write=")); Serial.print(rd1(0x75));
  Serial.print(F(" ax_h_after_write=")); Serial.print(rd1(0x3B));
  // Auto-increment on writes: SMPLRT_DIV, CONFIG, GYRO_CONFIG in one burst.
  Wire.beginTransmission(addr);
  Wire.write(0x19); Wire.write(3); Wire.write(2); Wire.write(0x08);
  Wire.endTransmission();
  uint8_t three[3] = {0, 0, 0};
  rd(0x19, three, 3);
  Serial.print(F(" burst_w=")); Serial.print(three[0]); Serial.print(',');
  Serial.print(three[1]); Serial.print(','); Serial.print(three[2]);
  Serial.println();

  // Asleep (reset state): no data, no interrupts.
  wr(0x38, 0x01);            // DATA_RDY_EN
  uint16_t e = countEdges(20000);
  printData("asleep", 0);
  Serial.print(F("asleep_edges=")); Serial.println(e);

  // DEVICE_RESET restores the defaults (and self-clears).
  wr(0x6B, 0x80);
  delay(2);
  Serial.print(F("reset pwr=")); Serial.print(rd1(0x6B));
  Serial.print(F(" smplrt=")); Serial.print(rd1(0x19));
  Serial.print(F(" gyrocfg=")); Serial.print(rd1(0x1B));
  Serial.print(F(" inten=")); Serial.println(rd1(0x38));

  // Wake, PLL clock, DLPF 1, 1 kHz, data-ready interrupt.
  wr(0x6B, 0x01);
  wr(0x1A, 0x01);
  wr(0x19, 0x00);
  wr(0x38, 0x01);
  Serial.print(F("awake pwr=")); Serial.println(rd1(0x6B));
  for (uint8_t k = 0; k < 4; k++) {
    wr(0x1C, k << 3);
    wr(0x1B, k << 3);
    delay(3);
    printData("range", k);
  }
  wr(0x1C, 0);
  wr(0x1B, 0);

  // Data-ready rate for (DLPF_CFG, SMPLRT_DIV).
  static const uint8_t cfgs[5][2] = {{1, 0}, {1, 9}, {0, 7}, {0, 0}, {3, 4}};
  for (uint8_t k = 0; k < 5; k++) {
    wr(0x1A, cfgs[k][0]);
    wr(0x19, cfgs[k][1]);
    delay(12);
    uint16_t n = countEdges(100000);
    Serial.print(F("rate dlpf=")); Serial.print(cfgs[k][0]);
    Serial.print(F(" div=")); Serial.print(cfgs[k][1]);
    Serial.print(F(" edges=")); Serial.println(n);
  }

  // Latched, active-low INT: the pin stays low until INT_STATUS is read.
  wr(0x1A, 1); wr(0x19, 9);           // 100 Hz
  wr(0x37, 0xA0);                     // INT_LEVEL=1 (active low), LATCH_INT_EN
  rd1(0x3A);
  delay(15);
  uint8_t held = digitalRead(kIntPin);
  uint8_t st = rd1(0x3A);
  uint8_t after = digitalRead(kIntPin);
  Serial.print(F("latch pin_before=")); Serial.print(held);
  Serial.print(F(" status=")); Serial.print(st);
  Serial.print(F(" pin_after=")); Serial.print(after);
  Serial.print(F(" status_again=")); Serial.println(rd1(0x3A));
  wr(0x37, 0x00);

  // FIFO: accel + gyro (12 bytes a sample) at 100 Hz.
  wr(0x38, 0x11);                     // FIFO_OFLOW_EN | DATA_RDY_EN
  wr(0x23, 0x78);
  wr(0x6A, 0x04);                     // FIFO_RESET, FIFO off
  rd1(0x3A);
  wr(0x6A, 0x40);                     // FIFO_EN
  uint32_t t0 = micros();
  delay(200);
  uint16_t c1 = fifoCount();
  uint32_t t1 = micros();
  Serial.print(F("fifo100 count=")); Serial.print(c1);
  Serial.print(F(" us=")); Serial.println(t1 - t0);
  // First FIFO record: accel X/Y/Z then gyro X/Y/Z, as the data registers.
  uint8_t rec[12];
  for (uint8_t i = 0; i < 12; i++) rec[i] = rd1(0x74);
  Serial.print(F("fiforec"));
  for (uint8_t i = 0; i < 6; i++) { Serial.print(' '); Serial.print(be16(rec + 2 * i)); }
  Serial.print(F(" count_after=")); Serial.println(fifoCount());
  // Burst read of FIFO_R_W pops without advancing the pointer.
  uint8_t burst[12];
  uint16_t before = fifoCount();
  rd(0x74, burst, 12);
  Serial.print(F("fifoburst before=")); Serial.print(before);
  Serial.print(F(" after=")); Serial.print(fifoCount());
  Serial.print(F(" ax=")); Serial.print(be16(burst));
  Serial.print(F(" gz=")); Serial.println(be16(burst + 10));
  // Fill past 1024 bytes at 1 kHz: 12 * 1000 bytes/s, so 150 ms overflows.
  wr(0x19, 0);
  rd1(0x3A);
  delay(150);
  uint8_t st2 = rd1(0x3A);
  Serial.print(F("fifofull count=")); Serial.print(fifoCount());
  Serial.print(F(" status=")); Serial.println(st2);
  // Temperature and gyro only: 2 + 6 = 8 bytes a sample at 100 Hz.
  wr(0x19, 9);
  wr(0x23, 0xF0);
  wr(0x6A, 0x44);                     // reset and keep enabled
  t0 = micros();
  delay(100);
  c1 = fifoCount();
  t1 = micros();
  Serial.print(F("fifo8 count=")); Serial.print(c1);
  Serial.print(F(" us=")); Serial.println(t1 - t0);
  wr(0x6A, 0x04);
  Serial.print(F("fiforeset count=")); Serial.println(fifoCount());
  Serial.print(F("fifoempty byte=")); Serial.println(rd1(0x74));

  // User offsets: XA_OFFS = 2048 (1 g at the +-16 g scale), ZG_OFFS_USR =
  // -328 (-10 deg/s at the +-1000 deg/s scale), read at +-2 g, +-250 deg/s.
  wr(0x1C, 0); wr(0x1B, 0);
  wr(0x06, 0x08); wr(0x07, 0x00);
  wr(0x17, 0xFE); wr(0x18, 0xB8);
  delay(15);                          // 100 Hz here: wait for a sample
  printData("offset", 0);
  wr(0x06, 0); wr(0x07, 0); wr(0x17, 0); wr(0x18, 0);

  // INT_RD_CLEAR: any read clears INT_STATUS.
  wr(0x37, 0x10);
  delay(15);
  rd1(0x75);
  Serial.print(F("rdclear status=")); Serial.println(rd1(0x3A));
  wr(0x37, 0x00);

  // Signal path reset clears the data registers.
  wr(0x6B, 0x41);                     // asleep again, so nothing refills them
  delay(2);
  wr(0x68, 0x07);
  printData("sigreset", 0);
  Serial.println(F("done"));
  Serial.flush();
  (void)b1;
  set_sleep_mode(SLEEP_MODE_IDLE);
  sleep_enable();
  cli();
  sleep_cpu();
}

void loop() {}
