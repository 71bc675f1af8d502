/* A test fake of the OpenHaptics HD API (3D Systems): the calls plugins/device_openhaptics makes,
 * declared from the public HD API reference (names, argument types, units: positions in mm,
 * forces in N, column-major 4x4 transforms). Written for Teleop Console's tests; it is not the
 * vendor's header. The numeric values of the constants are this fake's own: the adapter only
 * uses the names, so it compiles unchanged against the real SDK.
 * tests/plugins/haptic_sdks/fake_hd_control.h scripts the fake device. */
#ifndef TELEOP_FAKE_HD_H
#define TELEOP_FAKE_HD_H

#ifdef __cplusplus
extern "C" {
#endif

typedef unsigned int HHD;
typedef unsigned int HDenum;
typedef int HDint;
typedef unsigned int HDuint;
typedef double HDdouble;
typedef unsigned char HDboolean;
typedef unsigned short HDushort;
typedef unsigned long HDulong;
typedef const char* HDstring;
typedef unsigned int HDerror;
typedef unsigned int HDCallbackCode;
typedef unsigned long HDSchedulerHandle;

#define HDCALLBACK
#define HDAPIENTRY
typedef HDCallbackCode(HDCALLBACK* HDSchedulerCallback)(void* pUserData);

/* Error information: hdGetError() pops the oldest error, or returns errorCode HD_SUCCESS. */
typedef struct {
  HDerror errorCode;
  int internalErrorCode;
  HHD hHD;
} HDErrorInfo;
#define HD_DEVICE_ERROR(X) (((X).errorCode) != HD_SUCCESS)

#define HD_DEFAULT_DEVICE ((HDstring)0)
#define HD_INVALID_HANDLE 0xFFFFFFFFu

/* Error codes. */
#define HD_SUCCESS 0x0000
#define HD_INVALID_ENUM 0x0100
#define HD_INVALID_VALUE 0x0101
#define HD_INVALID_OPERATION 0x0102
#define HD_BAD_HANDLE 0x0104
#define HD_WARM_MOTORS 0x0200
#define HD_EXCEEDED_MAX_FORCE 0x0201
#define HD_EXCEEDED_MAX_FORCE_IMPULSE 0x0202
#define HD_EXCEEDED_MAX_VELOCITY 0x0203
#define HD_FORCE_ERROR 0x0204
#define HD_DEVICE_FAULT 0x0300
#define HD_DEVICE_ALREADY_INITIATED 0x0301
#define HD_COMM_ERROR 0x0302
#define HD_COMM_CONFIG_ERROR 0x0303
#define HD_TIMER_ERROR 0x0304
#define HD_ILLEGAL_BEGIN 0x0400
#define HD_ILLEGAL_END 0x0401
#define HD_FRAME_ERROR 0x0402
#define HD_INVALID_PRIORITY 0x0500
#define HD_SCHEDULER_FULL 0x0501
#define HD_INVALID_LICENSE 0x0600

/* Capabilities for hdEnable / hdDisable. */
#define HD_FORCE_OUTPUT 0x4000
#define HD_MAX_FORCE_CLAMPING 0x4001
#define HD_FORCE_RAMPING 0x4002
#define HD_SOFTWARE_FORCE_LIMIT 0x4003

/* Parameters. */
#define HD_CURRENT_BUTTONS 0x2000
#define HD_CURRENT_POSITION 0x2050
#define HD_CURRENT_TRANSFORM 0x2052
#define HD_CURRENT_FORCE 0x2700
#define HD_NOMINAL_MAX_FORCE 0x2603
#define HD_NOMINAL_MAX_CONTINUOUS_FORCE 0x2604
#define HD_DEVICE_MODEL_TYPE 0x2501
#define HD_CALIBRATION_STYLE 0x2651

/* Buttons (bits of HD_CURRENT_BUTTONS). */
#define HD_DEVICE_BUTTON_1 (1 << 0)
#define HD_DEVICE_BUTTON_2 (1 << 1)
#define HD_DEVICE_BUTTON_3 (1 << 2)
#define HD_DEVICE_BUTTON_4 (1 << 3)

/* Calibration: styles (bits of HD_CALIBRATION_STYLE) and the status of hdCheckCalibration. */
#define HD_CALIBRATION_ENCODER_RESET (1 << 0)
#define HD_CALIBRATION_AUTO (1 << 1)
#define HD_CALIBRATION_INKWELL (1 << 2)
#define HD_CALIBRATION_OK 0x5000
#define HD_CALIBRATION_NEEDS_UPDATE 0x5001
#define HD_CALIBRATION_NEEDS_MANUAL_INPUT 0x5002

/* Scheduler. */
#define HD_CALLBACK_DONE 0
#define HD_CALLBACK_CONTINUE 1
#define HD_MAX_SCHEDULER_PRIORITY 0xFFFF
#define HD_MIN_SCHEDULER_PRIORITY 0
#define HD_DEFAULT_SCHEDULER_PRIORITY 0x7FFF

/* Devices. */
HHD HDAPIENTRY hdInitDevice(HDstring pConfigName);
void HDAPIENTRY hdDisableDevice(HHD hHD);
void HDAPIENTRY hdMakeCurrentDevice(HHD hHD);
void HDAPIENTRY hdBeginFrame(HHD hHD);
void HDAPIENTRY hdEndFrame(HHD hHD);
void HDAPIENTRY hdEnable(HDenum cap);
void HDAPIENTRY hdDisable(HDenum cap);
HDboolean HDAPIENTRY hdIsEnabled(HDenum cap);

/* State. */
void HDAPIENTRY hdGetIntegerv(HDenum pname, HDint* params);
void HDAPIENTRY hdGetDoublev(HDenum pname, HDdouble* params);
HDstring HDAPIENTRY hdGetString(HDenum pname);
void HDAPIENTRY hdSetDoublev(HDenum pname, const HDdouble* params);

/* Errors. */
HDErrorInfo HDAPIENTRY hdGetError(void);
HDstring HDAPIENTRY hdGetErrorString(HDerror errorCode);

/* Calibration. */
HDenum HDAPIENTRY hdCheckCalibration(void);
void HDAPIENTRY hdUpdateCalibration(HDenum style);

/* Scheduler. */
void HDAPIENTRY hdStartScheduler(void);
void HDAPIENTRY hdStopScheduler(void);
HDSchedulerHandle HDAPIENTRY hdScheduleAsynchronous(HDSchedulerCallback pCallback, void* pUserData,
                                                    HDushort nPriority);
void HDAPIENTRY hdUnschedule(HDSchedulerHandle hHandle);

#ifdef __cplusplus
}
#endif

#endif /* TELEOP_FAKE_HD_H */
