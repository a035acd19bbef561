//! The physics core: every relation of the ring–liner model, SI throughout,
//! with no dependency on any user interface.

pub mod asperity;
pub mod bore;
pub mod conjunction;
pub mod cylinder_pressure;
pub mod elastic_film;
pub mod face_profile;
pub mod gas;
pub mod interp;
pub mod kinematics;
pub mod liner_temperature;
pub mod lubricant;
pub mod reynolds;
pub mod ring;
pub mod ring_tension;
pub mod shear;
