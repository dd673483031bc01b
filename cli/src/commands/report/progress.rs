//! The report's progress bar: one stage at a time on stderr.

/// A stage-by-stage progress bar on stderr (a no-op when hidden).
pub struct Progress(Option<indicatif::ProgressBar>);

impl Progress {
    /// A bar of `stages` stages, shown when `show`.
    pub fn new(show: bool, stages: u64) -> Self {
        if !show {
            return Progress(None);
        }
        let bar = indicatif::ProgressBar::new(stages);
        if let Ok(style) =
            indicatif::ProgressStyle::with_template("{spinner} [{bar:30}] {pos}/{len} {msg}")
        {
            bar.set_style(style.progress_chars("=> "));
        }
        bar.enable_steady_tick(std::time::Duration::from_millis(120));
        Progress(Some(bar))
    }
    /// Starts stage `msg` (the previous one, if any, is done).
    pub fn stage(&self, msg: &'static str) {
        if let Some(b) = &self.0 {
            if !b.message().is_empty() {
                b.inc(1);
            }
            b.set_message(msg);
        }
    }
    /// Clears the bar.
    pub fn done(&self) {
        if let Some(b) = &self.0 {
            b.finish_and_clear();
        }
    }
}
