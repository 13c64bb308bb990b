/* Encoder of the `pdr` frame format (see pdr_driver/PROTOCOL.md) for module firmware.
 * Plain C99, header only, no allocation, no dependency beyond <stdint.h>/<stddef.h>/<string.h>.
 * Every function writes one complete frame into buf and returns its size in bytes, or 0 when
 * cap is too small. All multi-byte fields are little-endian. */
#ifndef PDR_DRIVER_PDR_PROTOCOL_ENCODE_H
#define PDR_DRIVER_PDR_PROTOCOL_ENCODE_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#define PDR_SYNC0 0xA5u
#define PDR_SYNC1 0x5Au
#define PDR_PROTOCOL_VERSION 1u
/* sync0 sync1 len type seq(2) timestamp_us(4) */
#define PDR_HEADER_SIZE 10u
#define PDR_CRC_SIZE 2u
/* len counts type, seq, timestamp and payload: len = PDR_LEN_OVERHEAD + payload size */
#define PDR_LEN_OVERHEAD 7u

#define PDR_TYPE_RAW_SAMPLE 0x01u
#define PDR_TYPE_STEP_EVENT 0x02u
#define PDR_TYPE_DEVICE_INFO 0x03u

#define PDR_RAW_SAMPLE_PAYLOAD 26u
#define PDR_STEP_EVENT_PAYLOAD 10u
#define PDR_DEVICE_INFO_PAYLOAD 39u
#define PDR_MAX_FRAME_SIZE (PDR_HEADER_SIZE + PDR_DEVICE_INFO_PAYLOAD + PDR_CRC_SIZE)

#define PDR_FLAG_GYRO 0x01u
#define PDR_FLAG_MAG 0x02u
#define PDR_FLAG_TEMPERATURE 0x04u

/* A raw sample. Physical values: accel [m/s^2] = accel[i] / 32768 * accel_fs_g * 9.80665,
 * gyro [rad/s] = gyro[i] / 32768 * gyro_fs_dps * pi / 180, mag [T] = mag[i] / 32768 * mag_fs_ut
 * * 1e-6, temperature [degC] = temperature_centi / 100. Fields whose flag is clear are ignored. */
typedef struct {
  uint8_t flags;
  uint8_t accel_fs_g;   /* full scale [g], 1..255 (e.g. 2, 4, 8, 16) */
  uint16_t gyro_fs_dps; /* full scale [deg/s] (e.g. 250, 500, 1000, 2000) */
  uint16_t mag_fs_ut;   /* full scale [uT] (e.g. 4900) */
  int16_t accel[3];
  int16_t gyro[3];
  int16_t mag[3];
  int16_t temperature_centi;
} pdr_raw_sample_t;

/* A step the module detected. The frame's timestamp is the step's end (next heel strike). */
typedef struct {
  uint32_t index;     /* step number since start-up */
  uint16_t length_mm; /* step length [mm] */
  int16_t heading_e4; /* ENU yaw of the walking direction [1e-4 rad], in [-31416, 31416] */
  uint16_t period_ms; /* step duration [ms] */
} pdr_step_event_t;

typedef struct {
  uint8_t protocol_version; /* PDR_PROTOCOL_VERSION */
  uint16_t rate_centihz;    /* nominal raw sample rate [0.01 Hz] */
  uint32_t serial_number;
  char model[16];    /* NUL-padded, not necessarily NUL-terminated */
  char firmware[16]; /* NUL-padded, not necessarily NUL-terminated */
} pdr_device_info_t;

/* CRC-16/CCITT-FALSE: polynomial 0x1021, initial value 0xFFFF, no reflection, no final xor
 * ("123456789" -> 0x29B1). Pass crc = 0xFFFF to start. */
static inline uint16_t pdr_crc16_update(uint16_t crc, const uint8_t* data, size_t size) {
  size_t i;
  int bit;
  for (i = 0; i < size; ++i) {
    crc = (uint16_t)(crc ^ ((uint16_t)data[i] << 8));
    for (bit = 0; bit < 8; ++bit) {
      crc = (crc & 0x8000u) ? (uint16_t)((crc << 1) ^ 0x1021u) : (uint16_t)(crc << 1);
    }
  }
  return crc;
}

static inline uint8_t* pdr_put_u16(uint8_t* p, uint16_t v) {
  p[0] = (uint8_t)(v & 0xFFu);
  p[1] = (uint8_t)(v >> 8);
  return p + 2;
}

static inline uint8_t* pdr_put_u32(uint8_t* p, uint32_t v) {
  p[0] = (uint8_t)(v & 0xFFu);
  p[1] = (uint8_t)((v >> 8) & 0xFFu);
  p[2] = (uint8_t)((v >> 16) & 0xFFu);
  p[3] = (uint8_t)(v >> 24);
  return p + 4;
}

static inline uint8_t* pdr_put_i16(uint8_t* p, int16_t v) { return pdr_put_u16(p, (uint16_t)v); }

/* Writes header (payload not yet) and returns the payload pointer, or NULL when cap is short. */
static inline uint8_t* pdr_begin_frame(uint8_t* buf, size_t cap, uint8_t type, size_t payload,
                                       uint16_t seq, uint32_t timestamp_us) {
  uint8_t* p = buf;
  if (cap < PDR_HEADER_SIZE + payload + PDR_CRC_SIZE) return NULL;
  *p++ = PDR_SYNC0;
  *p++ = PDR_SYNC1;
  *p++ = (uint8_t)(PDR_LEN_OVERHEAD + payload);
  *p++ = type;
  p = pdr_put_u16(p, seq);
  p = pdr_put_u32(p, timestamp_us);
  return p;
}

/* Appends the CRC over len..payload end; returns the frame size. */
static inline size_t pdr_end_frame(uint8_t* buf, size_t payload) {
  const size_t covered = PDR_HEADER_SIZE - 2u + payload;
  const uint16_t crc = pdr_crc16_update(0xFFFFu, buf + 2, covered);
  pdr_put_u16(buf + 2 + covered, crc);
  return PDR_HEADER_SIZE + payload + PDR_CRC_SIZE;
}

static inline size_t pdr_encode_raw_sample(uint8_t* buf, size_t cap, uint16_t seq,
                                           uint32_t timestamp_us, const pdr_raw_sample_t* s) {
  int i;
  uint8_t* p =
      pdr_begin_frame(buf, cap, PDR_TYPE_RAW_SAMPLE, PDR_RAW_SAMPLE_PAYLOAD, seq, timestamp_us);
  if (p == NULL) return 0;
  *p++ = s->flags;
  *p++ = s->accel_fs_g;
  p = pdr_put_u16(p, s->gyro_fs_dps);
  p = pdr_put_u16(p, s->mag_fs_ut);
  for (i = 0; i < 3; ++i) p = pdr_put_i16(p, s->accel[i]);
  for (i = 0; i < 3; ++i) p = pdr_put_i16(p, s->gyro[i]);
  for (i = 0; i < 3; ++i) p = pdr_put_i16(p, s->mag[i]);
  pdr_put_i16(p, s->temperature_centi);
  return pdr_end_frame(buf, PDR_RAW_SAMPLE_PAYLOAD);
}

static inline size_t pdr_encode_step_event(uint8_t* buf, size_t cap, uint16_t seq,
                                           uint32_t timestamp_us, const pdr_step_event_t* e) {
  uint8_t* p =
      pdr_begin_frame(buf, cap, PDR_TYPE_STEP_EVENT, PDR_STEP_EVENT_PAYLOAD, seq, timestamp_us);
  if (p == NULL) return 0;
  p = pdr_put_u32(p, e->index);
  p = pdr_put_u16(p, e->length_mm);
  p = pdr_put_i16(p, e->heading_e4);
  pdr_put_u16(p, e->period_ms);
  return pdr_end_frame(buf, PDR_STEP_EVENT_PAYLOAD);
}

static inline size_t pdr_encode_device_info(uint8_t* buf, size_t cap, uint16_t seq,
                                            uint32_t timestamp_us, const pdr_device_info_t* d) {
  uint8_t* p =
      pdr_begin_frame(buf, cap, PDR_TYPE_DEVICE_INFO, PDR_DEVICE_INFO_PAYLOAD, seq, timestamp_us);
  if (p == NULL) return 0;
  *p++ = d->protocol_version;
  p = pdr_put_u16(p, d->rate_centihz);
  p = pdr_put_u32(p, d->serial_number);
  memcpy(p, d->model, 16);
  memcpy(p + 16, d->firmware, 16);
  return pdr_end_frame(buf, PDR_DEVICE_INFO_PAYLOAD);
}

#endif /* PDR_DRIVER_PDR_PROTOCOL_ENCODE_H */
