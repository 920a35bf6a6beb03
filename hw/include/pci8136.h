/*
 * pci8136.h: the ADLINK PCI-8136 vendor C API as armbench uses it.
 *
 * The vendor library is a Windows/DOS, I/O-port based C API that is not redistributable. The
 * function NAMES below are the ones listed in docs/references.md section 4 (taken from the
 * vendor documentation and a user program). Where the argument list was not given there, the
 * signature is OUR READING, marked "(our reading)": it follows the pattern of the documented calls
 * (card number first, channel second, results through pointers, an I16 error code returned).
 *
 * Two libraries implement this header, chosen at link time (CMake option ARMBENCH_PCI8136_LIB):
 *   - the vendor library (set ARMBENCH_PCI8136_LIB to its path), or
 *   - armbench_virtual_pci8136 (hw/virtual_pci8136): the same API backed by the simulated robot.
 * armbench-rt calls the card through this header only; which library implements it is named by
 * pci8136_backend() (pci8136_backend.hpp), which each backend's link target defines.
 *
 * Card resources: 6 D/A outputs (+-10 V), 6 A/D inputs, 6 encoder counters (32 bit), 19 digital
 * inputs; at most 4 cards per PC.
 *
 * Digital input layout read by _8136_D_InputA (an inference, docs/references.md section 4: "origin
 * and +-limit per axis plus an alarm bit"): 19 = 6 x 3 + 1, so for axis a = 0..5
 *   bit 3a     ORG   origin (home) switch
 *   bit 3a + 1 +EL   positive end-limit switch
 *   bit 3a + 2 -EL   negative end-limit switch
 *   bit 18     ALM   servo amplifier alarm (shared by the amplifier rack)
 * A set bit means "active" (switch closed / alarm raised); the active level is our reading.
 */
#ifndef ARMBENCH_PCI8136_H
#define ARMBENCH_PCI8136_H

#ifdef __cplusplus
extern "C" {
#endif

typedef short I16;
typedef int I32;
typedef unsigned short U16;
typedef unsigned int U32;
typedef double F64;

/* Card limits. */
#define PCI8136_MAX_CARDS 4
#define PCI8136_NUM_DA 6
#define PCI8136_NUM_AD 6
#define PCI8136_NUM_ENCODERS 6
#define PCI8136_NUM_DI 19
#define PCI8136_DA_VOLT_MAX 10.0

/* Digital input bits (see the layout above; our inference). */
#define PCI8136_DI_ORG(axis) (3 * (axis))
#define PCI8136_DI_PEL(axis) (3 * (axis) + 1)
#define PCI8136_DI_MEL(axis) (3 * (axis) + 2)
#define PCI8136_DI_ALM 18

/* _8136_P_Set_Input_Type: format and multiplier (our reading of "A/B, CW/CCW, pulse/dir; x1/x2/x4"). */
#define PCI8136_ENC_AB_PHASE 0
#define PCI8136_ENC_CW_CCW 1
#define PCI8136_ENC_PULSE_DIR 2
#define PCI8136_ENC_X1 1
#define PCI8136_ENC_X2 2
#define PCI8136_ENC_X4 4

/*
 * Error codes. docs/references.md section 4 gives only "0 (no error) to 27". The names and the numbers
 * 1..27 are OUR READING, after the naming pattern of ADLINK's motion/DAQ card libraries; only
 * ERR_NoError = 0 is certain. armbench-rt treats every non-zero code as a failure and prints the
 * name from pci8136_error_name() (declared in pci8136_errors.h, an armbench helper).
 * Macros, as vendor headers of that generation have them (plain I16 values, no enum type).
 */
#define ERR_NoError 0
#define ERR_BoardNoInit 1            /* a call before _8136_Initial, or after _8136_S_Close */
#define ERR_InvalidBoardNumber 2     /* cardNo outside 0 .. existCards-1 */
#define ERR_InitializedBoardNumber 3 /* _8136_Initial called twice without _8136_S_Close */
#define ERR_BaseAddressError 4
#define ERR_BaseAddressConflict 5
#define ERR_DuplicateBoardSetting 6
#define ERR_DuplicateIrqSetting 7
#define ERR_PCIBiosNotExist 8
#define ERR_PCIIrqNotExist 9
#define ERR_PCICardNotExist 10   /* no PCI-8136 found on the bus */
#define ERR_InvalidChannel 11    /* D/A, A/D or DI channel out of range */
#define ERR_InvalidEncoder 12    /* encoder index out of range */
#define ERR_InvalidInputType 13  /* _8136_P_Set_Input_Type format not supported */
#define ERR_InvalidMultiplier 14 /* _8136_P_Set_Input_Type multiplier not 1, 2 or 4 */
#define ERR_InvalidVoltage 15    /* a non-finite voltage */
#define ERR_InvalidValue 16      /* a D/A code outside the converter range */
#define ERR_AnalogNoInit 17      /* D/A or A/D used before _8136_A_Initial */
#define ERR_EncoderNoInit 18     /* encoder used before _8136_P_Initial */
#define ERR_NullPointer 19
#define ERR_TimerValueError 20
#define ERR_IntNotSupported 21
#define ERR_IntEnableFail 22
#define ERR_DeviceOpenFail 23
#define ERR_DeviceIoFail 24
#define ERR_DriverVersionMismatch 25
#define ERR_OSVersionError 26
#define ERR_Unknown 27

/* ---- system ---- */
/* Finds and opens the cards; *existCards = number found (0..4). Returns ERR_PCICardNotExist when none. */
I16 _8136_Initial(I16* existCards);
/* Closes every card (our reading: no arguments). */
I16 _8136_S_Close(void);
/* Sets the card's interval timer (our reading: 16-bit timer count). */
I16 _8136_S_Set_Timer_Value(I16 cardNo, U16 timerValue);
/* Enables the card interrupt (our reading: an interrupt-source mask). armbench polls, never uses it. */
I16 _8136_INT_Enable(I16 cardNo, U16 intType);

/* ---- analog ---- */
I16 _8136_A_Initial(I16 cardNo);
/* Writes one D/A channel in volts; the card clamps to +-10 V and quantizes to its converter. */
I16 _8136_A_Write_Volt(I16 cardNo, I16 channel, F64 volt);
/* Writes one D/A channel as a raw converter code (our reading: signed, offset-binary removed). */
I16 _8136_A_Write_Value(I16 cardNo, I16 channel, I16 value);
/* Reads one A/D channel in volts / as a raw code (our reading of the argument list). */
I16 _8136_A_Read_Volt(I16 cardNo, I16 channel, F64* volt);
I16 _8136_A_Read_Value(I16 cardNo, I16 channel, I16* value);

/* ---- encoder ---- */
I16 _8136_P_Initial(I16 cardNo);
I16 _8136_P_Set_Input_Type(I16 cardNo, I16 encoder, I16 format, I16 multiplier);
/* Reads the 32-bit counter (wraps modulo 2^32). */
I16 _8136_P_Read(I16 cardNo, I16 encoder, I32* count);
/* Clears one counter to zero (our reading: per encoder). */
I16 _8136_P_Clear(I16 cardNo, I16 encoder);

/* ---- digital input ---- */
/* Reads one input bit (our reading: value 0 or 1 through a pointer). */
I16 _8136_D_Input(I16 cardNo, I16 channel, I16* value);
/* Reads all 19 inputs as a bit field (bit n = input n). */
I16 _8136_D_InputA(I16 cardNo, I32* value);

#ifdef __cplusplus
}
#endif

#endif /* ARMBENCH_PCI8136_H */
