// The slide lint's blocklist (src/build/lint.ts): spacing and particle mistakes fixed in the deck,
// so the next edit cannot bring them back. Each entry is matched in slide text, speaker notes and
// boxes (not in code or math). Add an entry whenever a proofreading pass fixes a new mistake.

export interface BlockedWord {
  /** The mistake, as a literal string or a pattern. */
  readonly wrong: string | RegExp;
  /** What to write instead (shown in the build error). */
  readonly right: string;
}

/** One name per concept: the lecture's term is 사원수. */
export const TERM_QUATERNION: BlockedWord = { wrong: '사원 수', right: '사원수' };

export const SPACING: readonly BlockedWord[] = [
  { wrong: '아직 까지', right: '아직까지' },
  { wrong: /고려 하(?=[지다였])/, right: '고려하' },
  { wrong: /회전 시키/, right: '회전시키' },
  { wrong: /해당 됨/, right: '해당됨' },
  { wrong: /정리 됨/, right: '정리됨' },
  { wrong: /성립 함/, right: '성립함' },
  { wrong: /변화 함/, right: '변화함' },
  { wrong: /가정 함/, right: '가정함' },
  { wrong: /복잡 함/, right: '복잡함' },
  { wrong: /반환 함/, right: '반환함' },
  { wrong: /유사 함/, right: '유사함' },
  { wrong: /의미 함/, right: '의미함' },
  { wrong: /표현 함/, right: '표현함' },
  { wrong: /사용 함/, right: '사용함' },
  { wrong: /나타 냄/, right: '나타냄' },
  { wrong: /표현 할 수/, right: '표현할 수' },
  { wrong: /결합 할 수/, right: '결합할 수' },
  { wrong: /생성 할 수/, right: '생성할 수' },
  { wrong: /적용 한 후/, right: '적용한 후' },
  { wrong: /수행 하/, right: '수행하' },
  { wrong: /수행 한/, right: '수행한' },
  { wrong: /보간 하면/, right: '보간하면' },
  { wrong: /보간 할 때/, right: '보간할 때' },
  { wrong: /주의 할 점/, right: '주의할 점' },
  { wrong: /주의 해야/, right: '주의해야' },
  { wrong: /회전 한다고/, right: '회전한다고' },
  { wrong: /회전 하면/, right: '회전하면' },
  { wrong: /회전 하는/, right: '회전하는' },
  { wrong: /로테이션 하는/, right: '로테이션하는' },
  { wrong: /(?<=[가-힣]) 이므로/, right: '…이므로 (붙여 씀)' },
  { wrong: /으로 부터/, right: '으로부터' },
  { wrong: /문제 점/, right: '문제점' },
  { wrong: /주어 졌/, right: '주어졌' },
  { wrong: /주어 진/, right: '주어진' },
  { wrong: /정도 씩/, right: '정도씩' },
  { wrong: /반 절 씩/, right: '반절씩' },
  { wrong: /특성 상/, right: '특성상' },
  { wrong: /계산 량/, right: '계산량' },
  { wrong: /위치 와 /, right: '위치와' },
  { wrong: /서로 끼리/, right: '서로' },
  { wrong: /서로간의/, right: '서로 간의' },
  { wrong: /다음주/, right: '다음 주' },
  { wrong: /(?<=[0-9])만원/, right: '만 원' },
  { wrong: /안됨/, right: '안 됨' },
  { wrong: /안되나/, right: '안 되나' },
  { wrong: /라디안 이어야/, right: '라디안이어야' },
  { wrong: /이해하는것/, right: '이해하는 것' },
  { wrong: /하는것과/, right: '하는 것과' },
  { wrong: /Degree of Freedom하나/, right: 'Degree of Freedom 하나' },
  { wrong: /두개의/, right: '두 개의' },
];

/** Particles after Latin or Greek words follow their pronunciation. */
export const PARTICLES: readonly BlockedWord[] = [
  { wrong: /Axis angle를/i, right: 'Axis angle을' },
  { wrong: /quaternion라고/i, right: 'quaternion이라고' },
  { wrong: /4x4을/, right: '4x4를' },
  { wrong: /slerp과/i, right: 'slerp와' },
  { wrong: /slerp이라고/i, right: 'slerp라고' },
  { wrong: /half-angle를/, right: 'half-angle을' },
  { wrong: /axis-angle라고/, right: 'axis-angle이라고' },
  { wrong: /\bangle는/, right: 'angle은' },
  { wrong: /\bangles 은/, right: 'angles는' },
  { wrong: /operations을/, right: 'operations를' },
  { wrong: /operation\(연산자\)를/, right: 'operation(연산자)을' },
  { wrong: /rotations 을/, right: 'rotations를' },
];

/** Every blocked word, for the lint. */
export const BLOCKLIST: readonly BlockedWord[] = [TERM_QUATERNION, ...SPACING, ...PARTICLES];
