import { describe, expect, it, vi } from 'vitest';
import { DRAFTS_KEY, MAX_DRAFT_FIELD, loadDraft, saveDraft } from '../../src/exercises/drafts';
import { STORAGE_KEY, type StorageLike } from '../../src/exercises/progress';
import { FULL_STORAGE, MemoryStorage } from './storage';

describe('drafts: the variant and the typed answers, kept per exercise', () => {
  it('round-trips the seed and the answers of each group, under their own key', () => {
    const s = new MemoryStorage();
    saveDraft(s, 'quat-rotate-vector', { seed: 12345, answers: { q: ['0.866', '-0.354', '', ''], rotated: ['', '', ''] } });
    expect(loadDraft(s, 'quat-rotate-vector')).toEqual({ seed: 12345, answers: { q: ['0.866', '-0.354', '', ''] } });
    expect(loadDraft(s, 'angle-lerp')).toBeNull();
    expect([...s.map.keys()]).toEqual([DRAFTS_KEY]);
    expect(DRAFTS_KEY).not.toBe(STORAGE_KEY);
  });

  it('keeps other exercises, unknown ids and unknown fields; drops an exercise back on its slide problem with nothing typed', () => {
    const s = new MemoryStorage();
    s.setItem(DRAFTS_KEY, JSON.stringify({ 'quat-from-the-future': { seed: 4 }, 'quat-basics': { seed: 7, answers: {}, note: 'kept' } }));
    saveDraft(s, 'angle-lerp', { seed: 0, answers: { naive: ['210'] } });
    saveDraft(s, 'quat-basics', { seed: 9, answers: { norm: ['3'] } });
    expect(JSON.parse(s.getItem(DRAFTS_KEY)!)).toEqual({
      'quat-from-the-future': { seed: 4 },
      'quat-basics': { seed: 9, answers: { norm: ['3'] }, note: 'kept' },
      'angle-lerp': { seed: 0, answers: { naive: ['210'] } },
    });
    saveDraft(s, 'angle-lerp', { seed: 0, answers: { naive: [''] } });
    expect(Object.keys(JSON.parse(s.getItem(DRAFTS_KEY)!))).toEqual(['quat-from-the-future', 'quat-basics']);
  });

  it('does not write an unchanged draft again', () => {
    const s = new MemoryStorage();
    saveDraft(s, 'quat-basics', { seed: 3, answers: { norm: ['3'] } });
    saveDraft(s, 'quat-basics', { seed: 3, answers: { norm: ['3'] } });
    expect(s.writes).toBe(1);
  });

  it('does not keep a field longer than MAX_DRAFT_FIELD (a stray paste)', () => {
    const s = new MemoryStorage();
    saveDraft(s, 'quat-basics', {
      seed: 0,
      answers: { norm: ['1'.repeat(MAX_DRAFT_FIELD + 1)], normalized: ['2/3', '1'.repeat(10_000), '0', '1/3'] },
    });
    expect(loadDraft(s, 'quat-basics')).toEqual({ seed: 0, answers: { normalized: ['2/3', '', '0', '1/3'] } });
  });

  it('survives missing, throwing and corrupted storage', () => {
    expect(loadDraft(null, 'quat-basics')).toBeNull();
    expect(() => saveDraft(null, 'quat-basics', { seed: 1, answers: {} })).not.toThrow();
    const throwing: StorageLike = {
      getItem: () => {
        throw new Error('SecurityError');
      },
      setItem: () => {
        throw new Error('SecurityError');
      },
    };
    expect(loadDraft(throwing, 'quat-basics')).toBeNull();
    expect(() => saveDraft(throwing, 'quat-basics', { seed: 1, answers: { norm: ['3'] } })).not.toThrow();
    for (const junk of [
      '{',
      '[]',
      'null',
      '{"quat-basics": 5}',
      '{"quat-basics": {"seed": -1}}',
      '{"quat-basics": {"seed": 2.5}}',
      '{"quat-basics": {"seed": "7"}}',
      '{"__proto__": {"seed": 1}}',
    ]) {
      const s = new MemoryStorage();
      s.setItem(DRAFTS_KEY, junk);
      expect(loadDraft(s, 'quat-basics'), junk).toBeNull();
      expect(({} as Record<string, unknown>).seed).toBeUndefined();
    }
    const s = new MemoryStorage();
    s.setItem(
      DRAFTS_KEY,
      '{"quat-basics": {"seed": 5, "answers": {"norm": [3, "x", null], "normalized": "no", "inverse": ["1","2","3","4","5","6","7","8","9"]}}}',
    );
    expect(loadDraft(s, 'quat-basics')).toEqual({ seed: 5, answers: { norm: ['', 'x', ''] } });
  });

  it('a full storage is said once per visit, for progress and answers together', async () => {
    vi.resetModules(); // "once per visit" is module state
    const drafts = await import('../../src/exercises/drafts');
    const progress = await import('../../src/exercises/progress');
    const full = FULL_STORAGE;
    const notify = vi.fn();
    drafts.saveDraft(full, 'quat-basics', { seed: 2, answers: { norm: ['3'] } }, notify);
    progress.record(full, 'quat-basics', 2, false, notify);
    drafts.saveDraft(full, 'angle-lerp', { seed: 4, answers: {} }, notify);
    expect(notify).toHaveBeenCalledTimes(1);
    expect(notify.mock.calls[0][0].text).toBe(
      `${progress.PROGRESS_UNSAVED}: 브라우저 저장 공간이 가득 찼습니다. 이 탭을 닫으면 이번에 푼 기록과 입력한 답은 사라집니다.`,
    );
  });
});
