// GravityCompensated: the library's full output as CSV over Serial (115200).
//
// It prints a CSV header, then after start-up (keep the sensor still and
// flat for about a second) a comment line with the sample period and one row
// per 20 ms of samples (50 rows a second). Lines starting with '#' are
// comments (start-up failures too).
//   # sample_period_us=2000
//   t_ms,roll,pitch,yaw,alpha,beta,mu,x_sum,y_sum,z_sum,lin_x,lin_y,lin_z,
//   vel_x,vel_y,vel_z,pos_x,pos_y,pos_z,flags,samples,dropped,errors
// Units: t_ms ms; roll..mu centi-degrees; x_sum..lin_z mg; vel_* mm/s;
// pos_* mm; flags the MG_* bits (decimal, see pipeline.h); samples, dropped,
// errors are counts since begin(). lin_* is the acceleration without
// gravity, in world axes (Z up), so it reads about 0 at rest at any tilt.
//
// A row is formatted into a buffer and handed to Serial only as fast as its
// transmit buffer has room, so printing never blocks loop() and no sample is
// missed (a blocking print of a whole row would take about 8 ms).
#include <MPU6050Gravity.h>
#include <stdlib.h>

MPU6050Gravity imu;

static uint8_t rowEvery = 10;          // samples per row: 20 ms of samples, set in setup()
static char row[240];                  // 23 fields of at most 11 characters, commas, newline
static uint8_t rowLen = 0;             // characters in row
static uint8_t rowSent = 0;            // characters already handed to Serial

static void addField(int32_t v, char sep)
{
    char num[12];
    ltoa(v, num, 10);
    for (const char *p = num; *p; ++p) row[rowLen++] = *p;
    row[rowLen++] = sep;
}

static void formatRow(const MotionResult &r)
{
    rowLen = 0;
    rowSent = 0;
    addField((int32_t)r.t_ms, ',');
    addField(r.roll_cdeg, ',');
    addField(r.pitch_cdeg, ',');
    addField(r.yaw_cdeg, ',');
    addField(r.alpha_cdeg, ',');
    addField(r.beta_cdeg, ',');
    addField(r.mu_cdeg, ',');
    addField(r.xSum_mg, ',');
    addField(r.ySum_mg, ',');
    addField(r.zSum_mg, ',');
    addField(r.linX_mg, ',');
    addField(r.linY_mg, ',');
    addField(r.linZ_mg, ',');
    addField(r.velX_mm_s, ',');
    addField(r.velY_mm_s, ',');
    addField(r.velZ_mm_s, ',');
    addField(r.posX_mm, ',');
    addField(r.posY_mm, ',');
    addField(r.posZ_mm, ',');
    addField(r.flags, ',');
    addField((int32_t)imu.processedSamples(), ',');
    addField((int32_t)imu.droppedSamples(), ',');
    addField(imu.errorCount(), '\n');
}

// Hand over what fits in Serial's transmit buffer now.
static void drainRow()
{
    int room = Serial.availableForWrite();
    while (rowSent < rowLen && room-- > 0) Serial.write(row[rowSent++]);
}

void setup()
{
    Serial.begin(115200);
    while (!Serial && millis() < 3000) {}   // Leonardo, Micro: wait for the USB port (not on a UNO)
    // The header first, and sent before begin() starts the sampling: at
    // 115200 baud its 133 bytes take 12 ms, during which loop() would miss
    // samples. Line ends are '\n' alone, as in the rows (println sends "\r\n").
    Serial.print(F("t_ms,roll,pitch,yaw,alpha,beta,mu,x_sum,y_sum,z_sum,lin_x,lin_y,lin_z,"
                   "vel_x,vel_y,vel_z,pos_x,pos_y,pos_z,flags,samples,dropped,errors\n"));
    Serial.flush();
    MpuStatus st;
    while ((st = imu.begin()) != MpuStatus::Ok) {
        Serial.print(F("# begin failed: "));
        Serial.print((const __FlashStringHelper *)mpuStatusName(st));
        Serial.print('\n');
        delay(1000);
    }
    Serial.print(F("# sample_period_us="));   // short: fits Serial's buffer
    Serial.print(imu.device().samplePeriod_us());
    Serial.print('\n');
    // A row every 20 ms of samples: 50 rows a second at any sample rate
    // up to 1 kHz (10 samples a row at the default 500 Hz).
    const uint32_t every = 20000UL / imu.device().samplePeriod_us();
    rowEvery = every == 0 ? 1 : (every > 255 ? 255 : (uint8_t)every);
}

void loop()
{
    static uint8_t n = 0;
    if (imu.update() && ++n >= rowEvery) {
        n = 0;
        // The serial line is faster than the rows (50 rows a second are
        // about 5.5 kB/s of its 11.5), so the previous row has always gone
        // by now; if it has not, finish it (blocking) rather than lose or
        // garble it.
        while (rowSent < rowLen) Serial.write(row[rowSent++]);
        formatRow(imu.result());
    }
    drainRow();
}
