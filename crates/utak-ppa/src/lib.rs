//! The cell loops of PPA, Utak's perceive-plan-act controller (Rowat 1979, chapter IV).
//!
//! Everything here sees the world only as a body gives it: graylevels with their fields'
//! geometry relative to Utak, touch, and the achieved amounts of actions.
//!
//! - [`fields`]: retinal fields and what a graylevel says about its field's count;
//! - [`cells`]: the per-square records of the world model, in Utak's frame;
//! - [`evidence`]: count constraints, their consistent labelling, and confidence (IV.6);
//! - [`perceiver`]: one perceive step (localise, predict, compare, accommodate);
//! - [`regions`]: edge and region finding, segments, turtle turns (IV.4.2.1);
//! - [`rooms`]: free space cut at its doorways, and lines of sight, for resolving tasks.
pub mod cells;
pub mod evidence;
pub mod fields;
pub mod perceiver;
pub mod regions;
pub mod rooms;
