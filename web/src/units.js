// The one place the page converts: controller units (J1 mm, J2..J6 deg) to the URDF's SI (m, rad).
export const JOINTS = ["J1", "J2", "J3", "J4", "J5", "J6"];
export const URDF_JOINTS = ["slide", "waist", "shoulder", "elbow", "wrist_pitch", "wrist_roll"];
export const unitOf = (j) => (j === 0 ? "mm" : "deg");
export const toSI = (j, v) => (j === 0 ? v / 1000 : (v * Math.PI) / 180);
