// The per-sample pipeline (see pipeline.h).
#include "pipeline.h"

#include <avr/interrupt.h>

MPU6050Gravity *MPU6050Gravity::active_ = nullptr;

// The INT pin's rising edge: start the burst read (MpuIntMode::AutoRead).
ISR(MPU6050_INT_vect)
{
    if (MPU6050Gravity::active_) MPU6050Gravity::active_->device().handleDataReady();
}

namespace {

uint16_t lsbPerG(MpuAccelRange r)
{
    // ACCEL_CONFIG.AFS_SEL in bits 4:3: 16384 >> AFS_SEL (PS 6.2).
    return (uint16_t)(16384u >> ((uint8_t)r >> 3));
}

uint16_t gyroLsbX10(MpuGyroRange r)
{
    // GYRO_CONFIG.FS_SEL: 131, 65.5, 32.8, 16.4 LSB per deg/s (PS 6.1).
    switch (r) {
    case MpuGyroRange::Dps250: return 1310;
    case MpuGyroRange::Dps500: return 655;
    case MpuGyroRange::Dps1000: return 328;
    default: return 164;
    }
}

int32_t toMg(int32_t counts, uint16_t lsb)
{
    const int32_t half = lsb / 2;
    return (counts >= 0 ? counts * 1000 + half : counts * 1000 - half) / lsb;
}

uint16_t estFlags(uint8_t f)
{
    // EST_* bits 0..5 are MG_* bits 0..5 (same meaning, same position).
    return (uint16_t)(f & 0x3F);
}

}  // namespace

MPU6050Gravity::MPU6050Gravity()
    : haveFeed_(false), lsbPerG_(16384), period_us_(1000), processed_(0), t_ms_(0),
      t_frac_us_(0), pendingFlags_(MG_INITIALISING), lastDropped_(0)
{
    feedLinear_[0] = feedLinear_[1] = feedLinear_[2] = 0;
    comp_ = GcResult();
    result_ = MotionResult();
    matrix_ = GcMatrix();
}

MpuStatus MPU6050Gravity::begin()
{
    PipelineConfig defaults;
    return begin(defaults);
}

MpuStatus MPU6050Gravity::begin(const PipelineConfig &config)
{
    config_ = config;
    if (active_ == this) active_ = nullptr;
    MpuStatus st = device_.begin(config.sensor);
    if (st != MpuStatus::Ok) return st;

    Mpu6050Calibration cal;
    bool haveCal = false;
    if (config.useStoredCalibration && loadCalibration(config.eepromAddress) == StoreStatus::Ok) {
        haveCal = true;
    }
    if (!haveCal && config.calibrationSamples) {
        st = device_.calibrate(config.calibrationSamples, cal, MpuAxis::ZPlus);
        if (st != MpuStatus::Ok) return st;
        if (!config.calibrateAccel) {
            cal.accelOffset[0] = cal.accelOffset[1] = cal.accelOffset[2] = 0;
            device_.setCalibration(cal);
        }
    }

    lsbPerG_ = lsbPerG(device_.accelRange());
    period_us_ = device_.samplePeriod_us();
    EstimatorSettings es = config.estimator;
    es.samplePeriod_us = period_us_;
    es.accelLsbPerG = lsbPerG_;
    es.gyroLsbPerDps_x10 = gyroLsbX10(device_.gyroRange());
    if (estimator_.begin(es) != EstStatus::Ok) return MpuStatus::BadArgument;
    if (integrator_.begin(period_us_, lsbPerG_) != IntStatus::Ok) return MpuStatus::BadArgument;
    // The calibration already removes the gyro bias: the estimator tracks
    // what is left of it from zero.

    processed_ = 0;
    t_ms_ = 0;
    t_frac_us_ = 0;
    haveFeed_ = false;
    pendingFlags_ = MG_INITIALISING;
    active_ = this;
    st = device_.enableDataReadyInterrupt(MpuIntMode::AutoRead);
    lastDropped_ = 0;
    return st;
}

uint32_t MPU6050Gravity::droppedSamples() const
{
    return (uint32_t)device_.overrunCount() + device_.droppedCount();
}

bool MPU6050Gravity::update()
{
    Mpu6050Raw s;
    const MpuStatus st = device_.pollSample(s);
    if (st == MpuStatus::NoData) return false;
    if (st != MpuStatus::Ok) {
        pendingFlags_ |= MG_SENSOR_ERROR;
        return false;
    }
    const uint16_t dropped = (uint16_t)(device_.overrunCount() + device_.droppedCount());
    if (dropped != lastDropped_) {
        pendingFlags_ |= MG_DROPPED;
        lastDropped_ = dropped;
    }
    process(s);
    return true;
}

void MPU6050Gravity::process(const Mpu6050Raw &raw)
{
    Mpu6050Raw s = raw;
    device_.correct(s);   // same ranges as the calibration: begin() set both
    const int16_t acc[3] = {s.ax, s.ay, s.az};
    const int16_t gyr[3] = {s.gx, s.gy, s.gz};
    uint16_t flags = 0;
    // A reading at full scale is a clipped one (PS 6.2: 16-bit ADCs).
    const int16_t rawAcc[3] = {raw.ax, raw.ay, raw.az};
    for (uint8_t i = 0; i < 3; ++i) {
        if (rawAcc[i] == INT16_MAX || rawAcc[i] == INT16_MIN) flags |= MG_SATURATED;
    }

    // 2. Estimate, fed with the previous sample's gravity-free acceleration.
    flags |= estFlags(estimator_.update(acc, gyr, haveFeed_ ? feedLinear_ : nullptr));

    // 3. Compensation with alpha = roll, beta = -pitch (compensation.h).
    const bangle_t alpha = estimator_.alpha();
    const bangle_t beta = estimator_.beta();
    const bangle_t mu = config_.muFromYaw ? estimator_.yaw() : (bangle_t)0;
    uint8_t gf;
    if (config_.mode == GcMode::Paper && mu == 0) {
        gf = gcComputeMatrixMu0(matrix_, alpha, beta);
    } else {
        gf = gcComputeMatrix(matrix_, config_.mode, alpha, beta, mu);
    }
    gcApply(matrix_, s.ax, s.ay, s.az, comp_.sum);
    gf |= gcLinear(comp_.sum, (int16_t)lsbPerG_, comp_.linear);
    comp_.flags = gf;
    if (gf & GC_CLAMPED) flags |= MG_CLAMPED;
    if (gf & (GC_SATURATED | GC_BAD_SCALE)) flags |= MG_SATURATED;

    // The feed for the next estimate: the exact gravity-free acceleration
    // (in Paper mode the model's own residual would look like acceleration
    // at two-axis tilts, so the exact one is taken in sensor axes).
    if (config_.mode == GcMode::Exact) {
        feedLinear_[0] = comp_.linear.x;
        feedLinear_[1] = comp_.linear.y;
        feedLinear_[2] = comp_.linear.z;
    } else {
        GcVector body;
        gcLinearBody(s.ax, s.ay, s.az, alpha, beta, (int16_t)lsbPerG_, body);
        feedLinear_[0] = body.x;
        feedLinear_[1] = body.y;
        feedLinear_[2] = body.z;
    }
    haveFeed_ = (flags & MG_INITIALISING) == 0;

    // 4. Velocity and displacement in world axes.
    const int32_t lin[3] = {comp_.linear.x, comp_.linear.y, comp_.linear.z};
    if (integrator_.update(lin, estimator_.yaw(), estimator_.still()) & INT_SATURATED) {
        flags |= MG_SATURATED;
    }

    ++processed_;
    // Time from the sample count and the configured period (exact, no clock).
    uint32_t frac = (uint32_t)t_frac_us_ + period_us_;
    while (frac >= 1000) {
        frac -= 1000;
        ++t_ms_;
    }
    t_frac_us_ = (uint16_t)frac;
    pendingFlags_ |= flags;
}

const MotionResult &MPU6050Gravity::result()
{
    MotionResult &r = result_;
    r.sample = processed_;
    r.t_ms = t_ms_;
    r.roll_cdeg = estimator_.roll_cdeg();
    r.pitch_cdeg = estimator_.pitch_cdeg();
    r.yaw_cdeg = estimator_.yaw_cdeg();
    r.alpha_cdeg = fxAngleToCentideg(estimator_.alpha());
    r.beta_cdeg = fxAngleToCentideg(estimator_.beta());
    r.mu_cdeg = config_.muFromYaw ? r.yaw_cdeg : 0;
    r.xSum_mg = toMg(comp_.sum.x, lsbPerG_);
    r.ySum_mg = toMg(comp_.sum.y, lsbPerG_);
    r.zSum_mg = toMg(comp_.sum.z, lsbPerG_);
    r.linX_mg = toMg(integrator_.accelWorld(0), lsbPerG_);
    r.linY_mg = toMg(integrator_.accelWorld(1), lsbPerG_);
    r.linZ_mg = toMg(integrator_.accelWorld(2), lsbPerG_);
    r.velX_mm_s = integrator_.velocity_mm_s(0);
    r.velY_mm_s = integrator_.velocity_mm_s(1);
    r.velZ_mm_s = integrator_.velocity_mm_s(2);
    r.posX_mm = integrator_.position_mm(0);
    r.posY_mm = integrator_.position_mm(1);
    r.posZ_mm = integrator_.position_mm(2);
    r.flags = pendingFlags_;
    pendingFlags_ = 0;
    return r;
}

StoreStatus MPU6050Gravity::saveCalibration(uint16_t address) const
{
    return ::saveCalibration(device_.calibration(), address);
}

StoreStatus MPU6050Gravity::loadCalibration(uint16_t address)
{
    Mpu6050Calibration cal;
    const StoreStatus st = ::loadCalibration(cal, address);
    if (st != StoreStatus::Ok) return st;
    device_.setCalibration(cal);
    estimator_.reset();
    haveFeed_ = false;
    pendingFlags_ |= MG_INITIALISING;
    return StoreStatus::Ok;
}
