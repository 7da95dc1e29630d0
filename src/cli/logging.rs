//! env_logger behind a bridge that hides the progress bar while a log line is written, so the
//! two never cut through each other. `-v` shows this crate's debug log (full error traces).
use indicatif::ProgressBar;
use std::sync::Mutex;

static BAR: Mutex<Option<ProgressBar>> = Mutex::new(None);

struct BarLogger {
    inner: env_logger::Logger,
}

impl log::Log for BarLogger {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        self.inner.enabled(metadata)
    }

    fn log(&self, record: &log::Record) {
        if !self.inner.matches(record) {
            return;
        }
        let bar = BAR.lock().ok().and_then(|b| b.clone());
        match bar {
            Some(bar) => bar.suspend(|| self.inner.log(record)),
            None => self.inner.log(record),
        }
    }

    fn flush(&self) {
        self.inner.flush();
    }
}

/// Installs the logger; `RUST_LOG` wins over `verbose` when set.
pub fn init(verbose: u8) {
    let default = match verbose {
        0 => "warn",
        1 => "warn,smush_viewer=debug",
        _ => "debug",
    };
    let logger =
        env_logger::Builder::from_env(env_logger::Env::default().default_filter_or(default))
            .build();
    let max = logger.filter();
    if log::set_boxed_logger(Box::new(BarLogger { inner: logger })).is_ok() {
        log::set_max_level(max);
    }
}

/// The bar log lines must suspend (`None` when it is finished).
pub fn set_bar(bar: Option<ProgressBar>) {
    if let Ok(mut b) = BAR.lock() {
        *b = bar;
    }
}

/// Prints an error line to stderr without cutting the progress bar.
pub fn error_line(msg: &str) {
    let bar = BAR.lock().ok().and_then(|b| b.clone());
    match bar {
        Some(bar) => bar.suspend(|| eprintln!("error: {msg}")),
        None => eprintln!("error: {msg}"),
    }
}
