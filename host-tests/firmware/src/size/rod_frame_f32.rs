//! Size probe: a full-frame f32 rod (Rod::new + position + with_frame + orientation). See docs/firmware.md.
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
        scenes::rod_frame::<f32>();
    }
}
