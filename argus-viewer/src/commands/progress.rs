//! What long commands show on stderr while they run (indicatif draws only on a terminal, so
//! pipes and files see nothing).

use indicatif::{ProgressBar, ProgressStyle};
use std::time::Instant;

/// How long work runs before [`with_spinner`] shows that it is still running.
const SPINNER_AFTER: std::time::Duration = std::time::Duration::from_secs(2);

/// Run `work`; if it takes longer than [`SPINNER_AFTER`], a spinner on stderr says `message`
/// and the time so far until it ends (indicatif draws it only on a terminal, so pipes and
/// files see nothing).
pub(crate) fn with_spinner<T: Send>(message: &str, work: impl FnOnce() -> T + Send) -> T {
    let done = std::sync::atomic::AtomicBool::new(false);
    std::thread::scope(|scope| {
        scope.spawn(|| {
            let started = Instant::now();
            while started.elapsed() < SPINNER_AFTER {
                if done.load(std::sync::atomic::Ordering::Relaxed) {
                    return;
                }
                std::thread::sleep(std::time::Duration::from_millis(50));
            }
            let spinner = ProgressBar::new_spinner()
                .with_style(
                    ProgressStyle::with_template("{spinner} {msg}, {elapsed}")
                        .expect("valid template"),
                )
                .with_elapsed(started.elapsed());
            spinner.set_message(message.to_string());
            while !done.load(std::sync::atomic::Ordering::Relaxed) {
                spinner.tick();
                std::thread::sleep(std::time::Duration::from_millis(100));
            }
            spinner.finish_and_clear();
        });
        let out = work();
        done.store(true, std::sync::atomic::Ordering::Relaxed);
        out
    })
}

/// A progress bar on stderr (indicatif draws it only on a terminal).
pub(crate) fn sim_bar(template: &str) -> ProgressBar {
    ProgressBar::new(1).with_style(
        ProgressStyle::with_template(template)
            .expect("valid template")
            .progress_chars("## "),
    )
}
