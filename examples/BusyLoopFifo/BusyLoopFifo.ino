// BusyLoopFifo: a sketch whose loop() is busy for longer than a sample
// period keeps every sample, in order, with FIFO mode.
//
// Here the "busy" part is delay(40) every 200 ms, standing for your own slow
// work (an SD card write, a long Serial print, a display refresh). The
// interrupt-driven reads queue 4 samples (8 ms at the default 500 samples a
// second); FIFO mode lets the MPU-6050 queue up to 84 (168 ms) in its own
// 1 KB FIFO, and imu.update() drains the backlog afterwards, one sample per
// call. A block longer than that overflows the FIFO: the lost samples are
// counted (droppedSamples()) and the next result is flagged MG_DROPPED,
// never lost silently.
//
// Wiring (UNO/Nano): VCC 5V (or 3.3V, per your breakout), GND, SDA A4, SCL A5,
// INT pin 2. Mega: SDA 20, SCL 21, INT pin 2. Leonardo, Micro: SDA 2, SCL 3,
// INT pin 7. Keep the sensor still for the first second: begin() calibrates
// at rest.
//
// Output (Serial Monitor at 115200 baud), one line a second:
//   processed=500 dropped=0 roll_cdeg=-3 pitch_cdeg=12
// processed and dropped count samples since begin(): processed grows by
// the sample rate (500 a second), dropped stays 0.
#include <MPU6050Gravity.h>

MPU6050Gravity imu;
static uint32_t lastBusy_ms, lastPrint_ms;

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    PipelineConfig cfg;
    cfg.useFifo = true;
    MpuStatus st;
    while ((st = imu.begin(cfg)) != MpuStatus::Ok) {
        Serial.print(F("begin failed: "));
        Serial.println((const __FlashStringHelper *)mpuStatusName(st));
        delay(1000);
    }
    lastBusy_ms = lastPrint_ms = millis();
}

void loop()
{
    // Take what has arrived: one sample per update() call that returns
    // true. It returns false while the next frames are still on the bus
    // (the reads run on the TWI interrupt), so this never waits long; the
    // next pass of loop() goes on with the backlog.
    while (imu.update()) {
    }

    const uint32_t now = millis();
    if (now - lastBusy_ms >= 200) {
        lastBusy_ms = now;
        delay(40);   // the sketch's own slow work: nobody calls update() meanwhile
    }
    if (now - lastPrint_ms >= 1000) {
        lastPrint_ms += 1000;
        const MotionResult &r = imu.result();
        Serial.print(F("processed="));
        Serial.print(imu.processedSamples());
        Serial.print(F(" dropped="));
        Serial.print(imu.droppedSamples());
        Serial.print(F(" roll_cdeg="));
        Serial.print(r.roll_cdeg);
        Serial.print(F(" pitch_cdeg="));
        Serial.println(r.pitch_cdeg);
    }
}
