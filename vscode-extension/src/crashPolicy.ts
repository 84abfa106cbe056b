/**
 * Decides whether to restart the language server after it exits unexpectedly: restart until it
 * has crashed `maxCrashes` times within `windowMs`, then stop and let the user restart it, so a
 * server that dies on start-up does not loop forever.
 */
export class CrashPolicy {
  private crashTimes: number[] = [];

  constructor(
    private readonly maxCrashes = 5,
    private readonly windowMs = 3 * 60 * 1000,
    private readonly now: () => number = Date.now,
  ) {}

  /** Records a crash; true when the server should be restarted. */
  shouldRestartAfterCrash(): boolean {
    const time = this.now();
    this.crashTimes = this.crashTimes.filter((t) => time - t < this.windowMs);
    this.crashTimes.push(time);
    return this.crashTimes.length < this.maxCrashes;
  }

  /** Crashes counted within the window (for the status message). */
  get recentCrashes(): number {
    return this.crashTimes.length;
  }

  /** A manual restart starts counting afresh. */
  reset(): void {
    this.crashTimes = [];
  }
}
