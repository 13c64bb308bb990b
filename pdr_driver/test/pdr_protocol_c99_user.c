/* Compiled as strict C99 to prove the firmware encoder header is C99. */
#include "pdr_driver/pdr_protocol_encode.h"

size_t pdr_c99_encode_example(uint8_t* buf, size_t cap);

/* A raw sample as a firmware would fill it: 1 g on z, 90 deg/s about x, 25.00 degC. */
size_t pdr_c99_encode_example(uint8_t* buf, size_t cap) {
  pdr_raw_sample_t s;
  memset(&s, 0, sizeof s);
  s.flags = PDR_FLAG_GYRO | PDR_FLAG_TEMPERATURE;
  s.accel_fs_g = 16;
  s.gyro_fs_dps = 2000;
  s.mag_fs_ut = 4900;
  s.accel[2] = 2048;
  s.gyro[0] = 1475; /* 1475 / 32768 * 2000 = 90.027 deg/s */
  s.temperature_centi = 2500;
  return pdr_encode_raw_sample(buf, cap, 0xFFFFu, 0x01020304u, &s);
}
