//! Size probe: a positions-only f64 rod (Rod::new + position). See docs/firmware.md.
#![no_std]
#![no_main]
#[path = "common.rs"]
mod common;
#[path = "scenes.rs"]
#[allow(dead_code)]
mod scenes;

#[cortex_m_rt::entry]
fn main() -> ! {
    loop {
        scenes::rod_pos::<f64>();
    }
}
